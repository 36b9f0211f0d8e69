#pragma once
// Snapshots of the window and of viewports as RGBA images, written as PNG
// through the render module's libpng writer (the same as headless snapshots).
#include <QString>
#include <vector>

#include "openflipper/render/png_io.h"

class QWidget;

namespace ofapp {

class ViewportWidget;

// What the widget shows, GL children included: rendered again by the widgets,
// or (from_screen) read back from the window system as it is displayed.
of::Image grab_widget(QWidget& w, bool from_screen = false);
of::Image grab_viewport(ViewportWidget& v, size_t i);  // renders viewport i now, its pixels
// The whole view as a width x height image of any size, put together from tiles of at most `tile`
// pixels a side (0: the GL limit); the same image a direct render gives (ViewportWidget::render_tiled).
of::Image grab_view_tiled(ViewportWidget& v, int width, int height, int tile = 0);
void write_png(const QString& path, const of::Image& img);  // throws on failure

}  // namespace ofapp
