#include "snapshot.h"

#include <QImage>
#include <QPixmap>
#include <QScreen>
#include <QWidget>
#include <cstring>
#include <stdexcept>
#include <string>

#include "viewport_widget.h"

namespace ofapp {

of::Image grab_widget(QWidget& w, bool from_screen) {
    QImage img = (from_screen ? w.screen()->grabWindow(w.winId()) : w.grab()).toImage().convertToFormat(QImage::Format_RGBA8888);
    of::Image out;
    out.width = img.width();
    out.height = img.height();
    out.channels = 4;
    out.pixels.resize(size_t(out.width) * out.height * 4);
    for (int y = 0; y < out.height; ++y)
        std::memcpy(&out.pixels[size_t(y) * out.width * 4], img.constScanLine(y), size_t(out.width) * 4);
    return out;
}

of::Image grab_viewport(ViewportWidget& v, size_t i) {
    v.render_now();
    of::Image out;
    out.channels = 4;
    out.pixels = v.read_color(i, out.width, out.height);
    return out;
}

of::Image grab_view_tiled(ViewportWidget& v, int width, int height, int tile) {
    if (width <= 0 || height <= 0) throw std::invalid_argument("snapshot size must be positive, got " + std::to_string(width) + "x" + std::to_string(height));
    of::Image out;
    out.width = width;
    out.height = height;
    out.channels = 4;
    out.pixels.resize(size_t(width) * size_t(height) * 4);
    v.render_tiled(width, height, tile, of::Eye::Center, out.pixels.data(), nullptr);
    return out;
}

void write_png(const QString& path, const of::Image& img) { of::write_png(path.toStdString(), img); }

}  // namespace ofapp
