#pragma once
// Renders a QwtPlot to PNG, SVG or PDF bytes at an exact pixel size and resolution, with no
// dialogs, so the GUI's export and the headless mode share it. Writing the bytes is the caller's
// (atomically, through wmr::writeFileAtomic).

#include <QByteArray>
#include <QSize>
#include <QRectF>
#include <QSizeF>
#include <string>

#include <qwt_scale_map.h>

class QwtPlot;

namespace wmr::ui {

enum class ImageFormat { Png, Svg, Pdf };
std::string formatExtension(ImageFormat format);  ///< "png", "svg", "pdf"

struct RenderSettings {
  QSize size{1200, 800};  ///< [px]; for SVG/PDF the page is this size at `dpi`
  int dpi = 150;
  /// The rectangle the plot is laid out in: the pixel size at 96 dpi, so that text keeps its
  /// point size whatever the resolution.
  QSizeF logicalSize() const { return QSizeF(size) * (96.0 / dpi); }
};

/// Where the data lands when the plot is rendered into a logical rectangle of this size: the
/// renderer's own scale maps of the bottom and left axes (logical units, 96 dpi).
struct CanvasGeometry {
  QwtScaleMap x, y;
};
CanvasGeometry canvasGeometryFor(QwtPlot& plot, const QSizeF& logical_size);

/// The plot must be laid out and replotted for `settings.size` first (FigureWidget::prepareFor).
QByteArray renderPlot(QwtPlot& plot, ImageFormat format, const RenderSettings& settings);

}  // namespace wmr::ui
