#include "plots/plot_exporter.hpp"

#include <QBuffer>
#include <QImage>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>
#include <qwt_plot.h>
#include <qwt_plot_renderer.h>
#include <qwt_scale_map.h>

#include "common/demand.hpp"

namespace wmr::ui {

std::string formatExtension(ImageFormat format) {
  switch (format) {
    case ImageFormat::Png: return "png";
    case ImageFormat::Svg: return "svg";
    case ImageFormat::Pdf: return "pdf";
  }
  WMR_DEMAND(false);
  return {};
}

namespace {

QwtPlotRenderer& configure(QwtPlotRenderer& renderer) {
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardBackground, false);
  renderer.setDiscardFlag(QwtPlotRenderer::DiscardCanvasBackground, false);
  return renderer;
}

/// A renderer that draws everything but the canvas and keeps the maps the canvas would get.
class CanvasProbe final : public QwtPlotRenderer {
 public:
  mutable CanvasGeometry geometry;
  void renderCanvas(const QwtPlot*, QPainter*, const QRectF&, const QwtScaleMap* maps) const override {
    geometry.x = maps[QwtPlot::xBottom];
    geometry.y = maps[QwtPlot::yLeft];
  }
};

}  // namespace

CanvasGeometry canvasGeometryFor(QwtPlot& plot, const QSizeF& logical_size) {
  CanvasProbe probe;
  configure(probe);
  QImage scratch(logical_size.toSize().expandedTo(QSize(1, 1)), QImage::Format_ARGB32);
  QPainter painter(&scratch);
  probe.render(&plot, &painter, QRectF(QPointF(0, 0), logical_size));
  return probe.geometry;
}

QByteArray renderPlot(QwtPlot& plot, ImageFormat format, const RenderSettings& settings) {
  QwtPlotRenderer renderer;
  configure(renderer);
  // Everything is laid out in a rectangle of logical units at 96 dpi and scaled to the pixels
  // asked for, so text keeps its point size and every format has the same layout.
  const QSize px = settings.size;
  const double scale = settings.dpi / 96.0;
  const QRectF logical(QPointF(0, 0), settings.logicalSize());
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (format == ImageFormat::Png) {
    QImage image(px, QImage::Format_ARGB32);
    image.fill(Qt::white);
    {
      QPainter painter(&image);
      painter.setRenderHint(QPainter::Antialiasing, true);
      painter.setRenderHint(QPainter::TextAntialiasing, true);
      painter.scale(scale, scale);
      renderer.render(&plot, &painter, logical);
    }
    image.setDotsPerMeterX(static_cast<int>(settings.dpi / 0.0254));
    image.setDotsPerMeterY(static_cast<int>(settings.dpi / 0.0254));
    image.save(&buffer, "PNG");
  } else if (format == ImageFormat::Svg) {
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setResolution(96);
    svg.setSize(px);
    svg.setViewBox(QRect(QPoint(0, 0), px));
    svg.setTitle(plot.title().text());
    QPainter painter(&svg);
    painter.scale(scale, scale);
    renderer.render(&plot, &painter, logical);
  } else {
    // A 96-dpi PDF page of the physical size px / dpi: its device units are the logical ones.
    QPdfWriter pdf(&buffer);
    pdf.setResolution(96);
    pdf.setPageSize(QPageSize(QSizeF(px.width() * 25.4 / settings.dpi, px.height() * 25.4 / settings.dpi),
                              QPageSize::Millimeter));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    pdf.setTitle(plot.title().text());
    QPainter painter(&pdf);
    renderer.render(&plot, &painter, QRectF(0, 0, pdf.width(), pdf.height()));
  }
  return bytes;
}

}  // namespace wmr::ui
