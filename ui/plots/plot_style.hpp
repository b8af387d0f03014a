#pragma once
// How every figure looks, so that print and screen agree: the colours, the fonts, the canvas, the
// texts and legend, a curve as every figure draws it, and the trajectory's equal axis scales. The
// plots' widgets (FigureWidget, ComparisonWidget, the study plots) and the panels that show them
// share these.

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QSizeF>
#include <QString>

class QwtPlot;
class QwtPlotCurve;
template <typename T>
class QwtSeriesData;

namespace wmr {
struct RunLog;
}

namespace wmr::ui {

// Colours that stay apart in grey print: a dark blue and a light orange, with black for the
// reference; second curves are dashed as well as differently coloured.
inline const QColor kBlue(31, 78, 156);
inline const QColor kOrange(230, 120, 20);
inline const QColor kBlack(0, 0, 0);
inline const QColor kGrey(120, 120, 120);
// A commanded value beside the actual one: the same hue, lighter, and dashed.
inline const QColor kLightBlue(110, 160, 225);
inline const QColor kLightOrange(245, 175, 105);

/// The plot's title and axis titles, and its legend, when `visible`; none of them otherwise.
void setTexts(QwtPlot* plot, const QString& title, const QString& x_title, const QString& y_title,
              const QString& y2_title, bool visible);

/// A curve as every figure draws it (2 px, antialiased, one point per pixel, in the legend).
QwtPlotCurve* addCurve(QwtPlot* plot, const QString& title, QwtSeriesData<QPointF>* data, const QColor& color,
                       Qt::PenStyle style, int y_axis = 0 /* QwtPlot::yLeft */);

/// Fonts, colours and the canvas used by every figure, so that print and screen agree.
void styleFigure(QwtPlot* plot);
/// Smaller type for plots on screen (titles 9 pt, axes and legend 8 pt); files keep the print sizes.
void useScreenFonts(QwtPlot& plot);

/// Sets the x and y ranges to cover `data` (plus a margin) with one metre as long on both axes
/// when the plot is rendered into a rectangle of this logical size.
void fitEqualScales(QwtPlot& plot, QRectF data, const QSizeF& logical_size);
/// The same for the plot as laid out on screen (its canvas's own maps).
void fitEqualScalesOnScreen(QwtPlot& plot, QRectF data);
/// The rectangle covering the robot's and the reference's paths.
QRectF pathBounds(const RunLog& log);

}  // namespace wmr::ui
