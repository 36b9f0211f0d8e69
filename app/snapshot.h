#pragma once
// Snapshots of the window and of viewports as RGBA images, written as PNG
// through the render module's libpng writer (the same as headless snapshots).
#include <QString>
#include <vector>

#include "openflipper/render/png_io.h"

class QWidget;

namespace ofapp {

class ViewportWidget;

of::Image grab_widget(QWidget& w);                   // what the widget shows, GL children included
of::Image grab_viewport(ViewportWidget& v, size_t i);  // renders viewport i now, its pixels
void write_png(const QString& path, const of::Image& img);  // throws on failure

}  // namespace ofapp
