#include "plots/image_document.hpp"

#include <QBuffer>
#include <QPainter>
#include <QPdfWriter>
#include <QSvgGenerator>

namespace wmr::ui {

QByteArray renderImage(const QImage& image, ImageFormat format, int dpi) {
  QByteArray bytes;
  QBuffer buffer(&bytes);
  buffer.open(QIODevice::WriteOnly);
  if (format == ImageFormat::Png) {
    QImage copy = image;
    copy.setDotsPerMeterX(static_cast<int>(dpi / 0.0254));
    copy.setDotsPerMeterY(static_cast<int>(dpi / 0.0254));
    copy.save(&buffer, "PNG");
  } else if (format == ImageFormat::Svg) {
    QSvgGenerator svg;
    svg.setOutputDevice(&buffer);
    svg.setSize(image.size());
    svg.setViewBox(QRect(QPoint(0, 0), image.size()));
    svg.setResolution(dpi);
    QPainter painter(&svg);
    painter.drawImage(QPoint(0, 0), image);
  } else {
    QPdfWriter pdf(&buffer);
    pdf.setResolution(dpi);
    pdf.setPageSize(QPageSize(QSizeF(image.width() * 25.4 / dpi, image.height() * 25.4 / dpi), QPageSize::Millimeter));
    pdf.setPageMargins(QMarginsF(0, 0, 0, 0));
    QPainter painter(&pdf);
    painter.drawImage(QRect(0, 0, pdf.width(), pdf.height()), image);
  }
  return bytes;
}

}  // namespace wmr::ui
