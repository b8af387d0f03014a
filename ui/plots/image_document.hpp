#pragma once
// A raster image (the robot view) as PNG, or placed on an SVG or PDF page of the same size.

#include <QByteArray>
#include <QImage>

#include "plots/plot_exporter.hpp"

namespace wmr::ui {

QByteArray renderImage(const QImage& image, ImageFormat format, int dpi);

}  // namespace wmr::ui
