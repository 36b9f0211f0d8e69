#include "snapshot.h"

#include <QImage>
#include <QPixmap>
#include <QScreen>
#include <QWidget>
#include <cstring>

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

void write_png(const QString& path, const of::Image& img) { of::write_png(path.toStdString(), img); }

}  // namespace ofapp
