#include "plots/figure_widget.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <QCoreApplication>
#include <QImage>
#include <QSet>
#include <QSvgRenderer>
#include <gtest/gtest.h>
#include <qwt_plot.h>
#include <qwt_plot_curve.h>
#include <qwt_legend_label.h>
#include <qwt_legend.h>
#include <qwt_plot_canvas.h>
#include <qwt_scale_engine.h>
#include <qwt_scale_map.h>

#include "plots/plot_exporter.hpp"
#include "plots/plot_style.hpp"
#include "plots/study_plots.hpp"
#include "support/paper_cases.hpp"
#include "support/test_effects.hpp"
#include "tuning/tuning_run.hpp"

namespace wmr::ui {
namespace {

std::shared_ptr<const RunLog> circleOneLog() {
  auto log = std::make_shared<RunLog>();
  testing::simulate(testing::loadPaperCase("circle-1"), log.get());
  return log;
}

/// circle-1 with another k1 (a baseline to compare with).
std::shared_ptr<const RunLog> circleOneWithK1(double k1) {
  Scenario s = testing::loadPaperCase("circle-1");
  s.gains.k1 = k1;
  auto log = std::make_shared<RunLog>();
  testing::simulate(s, log.get());
  return log;
}

/// A figure as the window shows it: interactive, on screen at this size, with a run.
std::unique_ptr<FigureWidget> shownFigure(std::size_t figure, QSize size, std::shared_ptr<const RunLog> log) {
  auto w = std::make_unique<FigureWidget>(runFigures()[figure]);
  w->enableInteraction();
  w->resize(size);
  w->show();
  QCoreApplication::processEvents();
  w->setRun(std::move(log));
  return w;
}

QImage renderPng(FigureWidget& w, const RenderSettings& settings) {
  w.prepareFor(settings.logicalSize());
  return QImage::fromData(renderPlot(*w.plot(), ImageFormat::Png, settings), "PNG");
}

int distinctColours(const QImage& image) {
  QSet<QRgb> colours;
  for (int y = 0; y < image.height(); y += 2)
    for (int x = 0; x < image.width(); x += 2) colours.insert(image.pixel(x, y));
  return colours.size();
}

int pixelsNear(const QImage& image, const QColor& colour, int tolerance, const QRect& area) {
  int n = 0;
  for (int y = area.top(); y <= area.bottom(); ++y)
    for (int x = area.left(); x <= area.right(); ++x) {
      const QColor c = image.pixelColor(x, y);
      if (std::abs(c.red() - colour.red()) <= tolerance && std::abs(c.green() - colour.green()) <= tolerance &&
          std::abs(c.blue() - colour.blue()) <= tolerance)
        ++n;
    }
  return n;
}

int darkPixels(const QImage& image, const QRect& area) {
  int n = 0;
  for (int y = area.top(); y <= area.bottom(); ++y)
    for (int x = area.left(); x <= area.right(); ++x)
      if (qGray(image.pixel(x, y)) < 100) ++n;
  return n;
}

const QColor kCurveBlue(31, 78, 156);

TEST(FigureWidgetTest, EveryRunFigureRendersAPngOfTheRequestedSizeWithItsCurves) {
  const auto log = circleOneLog();
  const RenderSettings settings{QSize(900, 600), 120};
  ASSERT_EQ(runFigures().size(), 6u);
  for (const FigureSpec& spec : runFigures()) {
    FigureWidget w(spec);
    w.setRun(log);
    const QImage image = renderPng(w, settings);
    ASSERT_FALSE(image.isNull()) << spec.id;
    EXPECT_EQ(image.size(), QSize(900, 600)) << spec.id;
    EXPECT_GT(distinctColours(image), 40) << spec.id << ": antialiased curves and text give many colours";
    // Every figure but the Lyapunov one (black) draws a curve in the first colour.
    if (spec.id != "lyapunov")
      EXPECT_GT(pixelsNear(image, kCurveBlue, 20, image.rect()), 300) << spec.id;
    else
      EXPECT_GT(darkPixels(image, image.rect().adjusted(100, 60, -20, -120)), 300);
  }
}

TEST(FigureWidgetTest, TrajectoryIsDrawnWhereTheDataIsWithEqualScales) {
  const auto log = circleOneLog();
  FigureWidget w(runFigures().front());
  w.setRun(log);
  const RenderSettings settings{QSize(1000, 700), 96};
  const QImage image = renderPng(w, settings);
  const CanvasGeometry g = canvasGeometryFor(*w.plot(), settings.logicalSize());
  // Equal scales: metres per pixel agree on both axes to 0.5 %.
  const double mx = std::abs(g.x.s2() - g.x.s1()) / std::abs(g.x.p2() - g.x.p1());
  const double my = std::abs(g.y.s2() - g.y.s1()) / std::abs(g.y.p2() - g.y.p1());
  EXPECT_NEAR(mx / my, 1.0, 0.005);
  const auto toPixel = [&](double x, double y) {
    return QPoint(static_cast<int>(std::lround(g.x.transform(x))), static_cast<int>(std::lround(g.y.transform(y))));
  };
  // The circle's leftmost point (0, 0) and its bottom (1, −1): both curves pass there.
  for (const QPointF p : {QPointF(0.0, 0.0), QPointF(1.0, -1.0)}) {
    const QPoint px = toPixel(p.x(), p.y());
    EXPECT_GT(pixelsNear(image, kCurveBlue, 40, QRect(px - QPoint(3, 3), QSize(7, 7))), 3) << p.x() << "," << p.y();
  }
  // The circle's centre (1, 0) is empty canvas.
  const QPoint centre = toPixel(1.0, 0.0);
  EXPECT_EQ(pixelsNear(image, kCurveBlue, 40, QRect(centre - QPoint(4, 4), QSize(9, 9))), 0);
}

TEST(FigureWidgetTest, OnScreenTheTrajectoryKeepsEqualScalesInItsCanvasOwnMaps) {
  // The window's trajectory fits its axes with the canvas's own layout, for any shape of plot.
  const auto log = circleOneLog();
  for (const QSize size : {QSize(700, 400), QSize(380, 620), QSize(500, 500)}) {
    const auto shown = shownFigure(0, size, log);
    FigureWidget& w = *shown;
    w.resetZoom();
    const QwtScaleMap x = w.plot()->canvasMap(QwtPlot::xBottom), y = w.plot()->canvasMap(QwtPlot::yLeft);
    const double mx = std::abs(x.s2() - x.s1()) / std::abs(x.p2() - x.p1());
    const double my = std::abs(y.s2() - y.s1()) / std::abs(y.p2() - y.p1());
    EXPECT_NEAR(mx / my, 1.0, 1e-9) << size.width() << "x" << size.height();
    // The whole circle (x in [0, 2], y in [-1, 1]) is inside, with the margin.
    EXPECT_LE(std::min(x.s1(), x.s2()), -0.05) << size.width();
    EXPECT_GE(std::max(x.s1(), x.s2()), 2.05) << size.width();
    EXPECT_LE(std::min(y.s1(), y.s2()), -1.05) << size.width();
    EXPECT_GE(std::max(y.s1(), y.s2()), 1.05) << size.width();
  }
}

TEST(FigureWidgetTest, TheCanvasFrameHasThePixelsOfTheStylesFrame) {
  // styleFigure's canvas fills its frame as strips (fast); Qwt's own canvas has the style draw it.
  const auto make = [](bool qwt_canvas) {
    auto plot = std::make_unique<QwtPlot>();
    styleFigure(plot.get());
    if (qwt_canvas) {
      auto* canvas = new QwtPlotCanvas(plot.get());
      canvas->setFrameStyle(static_cast<int>(QFrame::Box) | static_cast<int>(QFrame::Plain));
      plot->setCanvas(canvas);
    }
    plot->resize(420, 300);
    plot->show();
    QCoreApplication::processEvents();
    plot->replot();
    return plot;
  };
  const auto ours = make(false), theirs = make(true);
  ASSERT_EQ(ours->canvas()->size(), theirs->canvas()->size());
  const QImage a = ours->canvas()->grab().toImage(), b = theirs->canvas()->grab().toImage();
  EXPECT_EQ(a, b);
  // And the frame is there: the corner pixel is the frame's colour, not the white canvas.
  EXPECT_NE(a.pixelColor(0, 0), QColor(Qt::white));
  EXPECT_EQ(a.pixelColor(a.width() / 2, a.height() - 1), a.pixelColor(0, 0));
}

TEST(FigureWidgetTest, TheCursorBoxTakesTheCornerThatHidesNoCurveNorMarker) {
  // Issue 15 (4): the cursor's box covered the curves (top right, whatever was there) and the
  // trajectory's covered a start marker. circle-1 at t = 8.2 s on laptop-sized plots (the
  // trajectory a wide one: with equal scales a corner of a squarer one always crosses the circle).
  const auto log = circleOneLog();
  for (const std::size_t figure : {std::size_t{0}, std::size_t{1}, std::size_t{2}}) {
    const auto shown = shownFigure(figure, QSize(figure == 0 ? 600 : 270, 230), log);
    FigureWidget& w = *shown;
    w.resetZoom();
    w.setTimeCursor(8.2);
    w.plot()->canvas()->grab();  // paints: the box is placed while it is drawn
    const QRectF box = w.cursorBox();
    const std::string id = runFigures()[figure].id;
    ASSERT_FALSE(box.isEmpty()) << id;
    const QwtScaleMap xm = w.plot()->canvasMap(QwtPlot::xBottom), ym = w.plot()->canvasMap(QwtPlot::yLeft);
    const auto inside = [&](double x, double y) { return box.contains(QPointF(xm.transform(x), ym.transform(y))); };
    std::size_t hidden = 0;
    for (const Sample& s : log->samples) {
      if (figure == 0) hidden += inside(s.x, s.y) + inside(s.x_r, s.y_r);
      if (figure == 1) hidden += inside(s.t, s.x_r - s.x) + inside(s.t, s.y_r - s.y);
      if (figure == 2) hidden += inside(s.t, s.e3);
    }
    EXPECT_EQ(hidden, 0u) << id << ": samples under the box";
    if (figure == 0) {
      const Sample& first = log->samples.front();
      EXPECT_FALSE(inside(first.x, first.y)) << "the robot's start marker";
      EXPECT_FALSE(inside(first.x_r, first.y_r)) << "the reference's start marker";
    } else {
      const double line = xm.transform(8.2);
      EXPECT_FALSE(line >= box.left() && line <= box.right()) << id << ": the cursor's line";
    }
  }
}

TEST(FigureWidgetTest, WithABaselineTheBoxIsNeverOverTheCursorsLineAndEachLineHoldsBothValues) {
  const auto log = circleOneLog(), other = circleOneWithK1(0.8);
  for (std::size_t figure = 1; figure < runFigures().size(); ++figure) {
    const auto shown = shownFigure(figure, QSize(620, 300), log);
    FigureWidget& w = *shown;
    w.setBaseline(other);
    const std::string id = runFigures()[figure].id;
    for (const double t : {2.0, 20.0, 37.0, 55.0}) {
      w.setTimeCursor(t);
      w.plot()->canvas()->grab();
      const QRectF box = w.cursorBox();
      ASSERT_FALSE(box.isEmpty()) << id;
      const double line = w.plot()->canvasMap(QwtPlot::xBottom).transform(t);
      // Where the box fits beside the line on either side (its margin and 2 px of room), it is there.
      const double room = std::max(line, w.plot()->canvas()->width() - line) - 4 - 2 - 1;
      if (box.width() < room) {
        EXPECT_FALSE(line >= box.left() - 2 && line <= box.right() + 2) << id << " at t = " << t;
      }
      EXPECT_EQ(box.left(), std::round(box.left())) << "on whole pixels";
    }
    // "run | baseline" on the first line, then each curve's two values on one line.
    const QStringList lines = w.cursorText().split('\n');
    EXPECT_EQ(lines.front(), "t = 55.00 s (run | baseline)") << id;
    const FigureSpec& spec = runFigures()[figure];
    ASSERT_EQ(lines.size(), static_cast<int>(spec.curves.size()) + 1) << id;
    const Sample* a = nullptr;
    const Sample* b = nullptr;
    for (const Sample& x : log->samples) if (std::abs(x.t - 55.0) < 1e-9) a = &x;
    for (const Sample& x : other->samples) if (std::abs(x.t - 55.0) < 1e-9) b = &x;
    ASSERT_TRUE(a && b);
    const QString first = lines[1];
    EXPECT_TRUE(first.endsWith(QString::number(spec.curves[0].y(*a), 'g', 4) + " | " + QString::number(spec.curves[0].y(*b), 'g', 4)))
        << id << ": " << first.toStdString();
    // A run's curve hidden: its value reads "–", the baseline's stays.
    w.setCurveHidden(spec.curves[0].title, true);
    w.setTimeCursor(55.0);
    EXPECT_TRUE(w.cursorText().split('\n')[1].contains("= – | " + QString::number(spec.curves[0].y(*b), 'g', 4)))
        << id << ": " << w.cursorText().toStdString();
  }
}

TEST(FigureWidgetTest, TheCursorBoxKeepsOffTheCursorsLineEvenOverACrowdedCorner) {
  // A baseline whose velocities chatter across the whole plot for t < 20 s: the left corners are
  // full of curve, the right ones hold the cursor's line at t = 50 s. The line is never covered
  // where a corner free of it exists, however many curve cells that corner hides.
  const auto log = circleOneLog();
  auto chatter = std::make_shared<RunLog>(*log);
  for (std::size_t i = 0; i < chatter->samples.size(); ++i) {
    Sample& x = chatter->samples[i];
    if (x.t >= 20.0) continue;
    const bool up = i % 2 == 0;
    x.v = x.v_c = up ? 0.16 : 0.0;
    x.omega = x.omega_c = up ? 0.2 : -0.5;
  }
  ASSERT_EQ(runFigures()[3].id, "velocity");
  const auto shown = shownFigure(3, QSize(500, 300), log);
  FigureWidget& w = *shown;
  w.setBaseline(chatter);
  w.setTimeCursor(50.0);
  w.plot()->canvas()->grab();
  const QRectF box = w.cursorBox();
  const double line = w.plot()->canvasMap(QwtPlot::xBottom).transform(50.0);
  ASSERT_LT(box.width(), line - 8) << "the box fits left of the line";
  EXPECT_FALSE(line >= box.left() - 2 && line <= box.right() + 2) << box.left() << " " << box.right() << " " << line;
}

TEST(FigureWidgetTest, OnASmallPlotTheBoxFitsInsideTheCanvasSmallerOrStacked) {
  // 1366 × 768 gives each plot about 200 × 140 pixels of canvas: "v = 0.09544 | 0.0978" at 9 pt
  // does not fit across; the box takes 8 pt, or the values stacked, and stays inside.
  const auto log = circleOneLog(), other = circleOneWithK1(0.6);
  for (const std::size_t figure : {std::size_t{0}, std::size_t{3}, std::size_t{4}}) {
    const auto shown = shownFigure(figure, QSize(270, 240), log);
    FigureWidget& w = *shown;
    w.setBaseline(other);
    w.setTimeCursor(15.7);
    w.plot()->canvas()->grab();
    const QRectF box = w.cursorBox(), canvas = w.plot()->canvas()->contentsRect();
    EXPECT_GE(box.left(), canvas.left()) << runFigures()[figure].id;
    EXPECT_LE(box.right(), canvas.right() + 1) << runFigures()[figure].id;
    EXPECT_GE(box.top(), canvas.top()) << runFigures()[figure].id;
    EXPECT_LE(box.bottom(), canvas.bottom() + 1) << runFigures()[figure].id;
  }
}

TEST(FigureWidgetTest, WhileTheCursorPlaysTheBoxKeepsItsTypeAndNeverNarrows) {
  // A new user saw the box switch fonts frame by frame on a small plot as the digits changed
  // (position error, t = 14.9 … 17.6 s, baseline pinned), and step off and onto the cursor's line.
  const auto log = circleOneLog(), other = circleOneWithK1(0.8);
  for (const std::size_t figure : {std::size_t{0}, std::size_t{1}, std::size_t{3}}) {
    const auto shown = shownFigure(figure, QSize(270, 240), log);
    FigureWidget& w = *shown;
    w.setBaseline(other);
    QRectF first;
    double widest = 0.0;
    for (double t = 14.9; t < 17.65; t += 0.1) {
      w.setTimeCursor(t);
      w.plot()->canvas()->grab();
      const QRectF box = w.cursorBox();
      if (first.isNull()) first = box;
      EXPECT_EQ(box.height(), first.height()) << runFigures()[figure].id << " at t = " << t;  // the same type and lines
      EXPECT_GE(box.width(), widest) << runFigures()[figure].id << " at t = " << t;
      widest = std::max(widest, box.width());
    }
  }
}

TEST(FigureWidgetTest, TheTrajectorysBoxNamesTheReferenceOnceWhenBothRunsShareIt) {
  const auto log = circleOneLog(), other = circleOneWithK1(0.8);
  const auto shown = shownFigure(0, QSize(600, 400), log);
  shown->setBaseline(other);
  shown->setTimeCursor(20.0);
  const QStringList side = shown->cursorText(true).split('\n'), stacked = shown->cursorText(false).split('\n');
  EXPECT_EQ(side.size(), 3);  // t, robot a | b, ref.
  EXPECT_TRUE(side[2].startsWith("ref. ") && !side[2].contains('|')) << side[2].toStdString();
  EXPECT_EQ(stacked.size(), 4);  // t, robot, ref., robot (baseline)
  EXPECT_TRUE(stacked[3].startsWith("robot (baseline) ")) << stacked[3].toStdString();
}

TEST(FigureWidgetTest, AHiddenCurvesLegendEntryIsGreyedOut) {
  const auto shown = shownFigure(1, QSize(500, 300), circleOneLog());
  const auto label_of = [&](const QString& title) -> QwtLegendLabel* {
    auto* legend = qobject_cast<QwtLegend*>(shown->plot()->legend());
    for (QwtPlotItem* item : shown->plot()->itemList())
      if (item->title().text() == title) return qobject_cast<QwtLegendLabel*>(legend->legendWidget(shown->plot()->itemToInfo(item)));
    return nullptr;
  };
  const QString title = runFigures()[1].curves[0].title;
  ASSERT_NE(label_of(title), nullptr);
  const QColor shown_colour = label_of(title)->palette().color(QPalette::WindowText);
  shown->setCurveHidden(title, true);
  EXPECT_TRUE(label_of(title)->isChecked());
  EXPECT_EQ(label_of(title)->palette().color(QPalette::WindowText), QColor(150, 150, 150));
  EXPECT_NE(shown_colour, QColor(150, 150, 150));
  shown->setCurveHidden(title, false);
  EXPECT_EQ(label_of(title)->palette().color(QPalette::WindowText), shown_colour);
}

TEST(FigureWidgetTest, APlantsLevelsAreDrawnOnTheFiguresOfTheirSignalsOnTheirAxes) {
  // The drives' ±τ_max and a module effect's two levels: 2 m/s on v (far above the run's 0.16 m/s
  // peak, so it leaves the axis alone) and ±0.1 rad/s on ω (which the run passes).
  Scenario s = testing::loadPaperCase("circle-1");
  s.plant.actuator = ActuatorLimits{};
  s.plant.actuator->max_torque_Nm = 0.2;
  EffectSpec drag = EffectSpec::defaults(testing::registryWithTestEffects().findPlantEffect("test_drag"));
  drag.values = {0.005, 0.01};
  s.plant.effects.push_back(drag);
  auto log = std::make_shared<RunLog>();
  testing::simulate(s, log.get());
  struct Drawn {
    double y;
    int axis;
    bool legend, autoscale;
  };
  const auto lines = [&](const std::string& id) {
    FigureWidget w(*std::find_if(runFigures().begin(), runFigures().end(), [&](const FigureSpec& f) { return f.id == id; }));
    w.setPlant(s.plant, s.robot);
    w.setRun(log);
    std::map<std::string, std::vector<Drawn>> out;
    for (QwtPlotItem* item : w.plot()->itemList(QwtPlotItem::Rtti_PlotCurve)) {
      auto* c = static_cast<QwtPlotCurve*>(item);
      const std::string title = c->title().text().toStdString();
      if (title.find("drive limit") == std::string::npos && title.find("test drag") == std::string::npos) continue;
      out[title].push_back({c->sample(0).y(), c->yAxis(), c->testItemAttribute(QwtPlotItem::Legend),
                            c->testItemAttribute(QwtPlotItem::AutoScale)});
    }
    return out;
  };
  const auto velocity = lines("velocity");
  ASSERT_EQ(velocity.size(), 3u);
  ASSERT_EQ(velocity.at("test drag 0.01 N").size(), 1u);  // one sign only
  const Drawn v = velocity.at("test drag 0.01 N")[0];
  EXPECT_EQ(v.y, 2.0);
  EXPECT_EQ(v.axis, QwtPlot::yLeft);
  EXPECT_TRUE(v.legend);
  EXPECT_FALSE(v.autoscale);
  const Drawn omega = velocity.at("test drag 1 mN·m")[0], below = velocity.at("test drag 1 mN·m (negative)")[0];
  EXPECT_DOUBLE_EQ(omega.y, 0.1);
  EXPECT_DOUBLE_EQ(below.y, -0.1);
  EXPECT_EQ(omega.axis, QwtPlot::yRight);
  EXPECT_TRUE(omega.autoscale);
  EXPECT_TRUE(omega.legend);
  EXPECT_FALSE(below.legend);
  const auto torque = lines("torque");
  ASSERT_EQ(torque.size(), 2u);
  EXPECT_EQ(torque.at("drive limit ±τ_max")[0].y, 0.2);
  EXPECT_EQ(torque.at("drive limit ±τ_max (negative)")[0].y, -0.2);
  EXPECT_TRUE(lines("trajectory").empty());
  EXPECT_TRUE(lines("position-error").empty());
}

TEST(FigureWidgetTest, ALevelFollowsEachRunOfTheSamePlantOverItsTimeAndItsSignal) {
  // A slider move or a duration edit keeps the plant, so the figure takes the fast path: the
  // level's line must still span the new run and scale by its torques.
  Scenario s = testing::loadPaperCase("circle-1");
  s.plant.actuator = ActuatorLimits{};
  s.plant.actuator->max_torque_Nm = 0.1;  // above 4 × the run's peak of 0.0085 N·m: off the axis
  const auto run = [&](double duration) {
    Scenario t = s;
    t.simulation.duration_s = duration;
    auto log = std::make_shared<RunLog>();
    testing::simulate(t, log.get());
    return log;
  };
  FigureWidget w(*std::find_if(runFigures().begin(), runFigures().end(), [](const FigureSpec& f) { return f.id == "torque"; }));
  const auto limit = [&]() -> QwtPlotCurve* {
    for (QwtPlotItem* item : w.plot()->itemList(QwtPlotItem::Rtti_PlotCurve))
      if (item->title().text() == "drive limit ±τ_max") return static_cast<QwtPlotCurve*>(item);
    return nullptr;
  };
  w.setPlant(s.plant, s.robot);
  w.setRun(run(30.0));
  ASSERT_NE(limit(), nullptr);
  EXPECT_NEAR(limit()->sample(1).x(), 30.0, 1e-9);
  EXPECT_FALSE(limit()->testItemAttribute(QwtPlotItem::AutoScale));
  QwtPlotCurve* const first = limit();
  w.setPlant(s.plant, s.robot);
  w.setRun(run(45.0));
  EXPECT_EQ(limit(), first) << "the same plant keeps its items";
  EXPECT_NEAR(limit()->sample(1).x(), 45.0, 1e-9);
  // A tighter drive is another plant: the level is drawn anew, and the torques now reach it.
  s.plant.actuator->max_torque_Nm = 0.01;
  w.setPlant(s.plant, s.robot);
  w.setRun(run(45.0));
  ASSERT_NE(limit(), nullptr);
  EXPECT_EQ(limit()->sample(0).y(), 0.01);
  EXPECT_TRUE(limit()->testItemAttribute(QwtPlotItem::AutoScale));
}

TEST(FigureWidgetTest, FiguresHaveText) {
  const auto log = circleOneLog();
  const RenderSettings settings{QSize(900, 600), 96};
  for (const FigureSpec& spec : runFigures()) {
    FigureWidget w(spec);
    w.setRun(log);
    const QImage with_text = renderPng(w, settings);
    w.setTextVisible(false);
    const QImage without = renderPng(w, settings);
    EXPECT_NE(with_text, without) << spec.id;
    // Titles, axis titles and the legend are dark glyphs: hundreds of pixels that go with them
    // (more than the larger canvas of the text-less figure adds in curve pixels).
    EXPECT_GT(darkPixels(with_text, with_text.rect()) - darkPixels(without, without.rect()), 600) << spec.id;
  }
}

TEST(FigureWidgetTest, SvgAndPdfAreValidDocuments) {
  const auto log = circleOneLog();
  FigureWidget w(runFigures()[1]);
  w.setRun(log);
  const RenderSettings settings{QSize(800, 500), 150};
  w.prepareFor(settings.logicalSize());
  const QByteArray svg = renderPlot(*w.plot(), ImageFormat::Svg, settings);
  QSvgRenderer parsed(svg);
  EXPECT_TRUE(parsed.isValid());
  EXPECT_EQ(parsed.viewBox().size(), QSize(800, 500));
  EXPECT_TRUE(svg.contains("Position tracking error"));
  const QByteArray pdf = renderPlot(*w.plot(), ImageFormat::Pdf, settings);
  EXPECT_TRUE(pdf.startsWith("%PDF-"));
  EXPECT_TRUE(pdf.trimmed().endsWith("%%EOF"));
  EXPECT_GT(pdf.size(), 2000);
}

TEST(FigureWidgetTest, ConvergenceFigureIsLogScaleWithBothCurves) {
  PsoOptions pso;
  pso.particles = 10;
  pso.iterations = 8;
  const TuningRecord record = tuneGains({testing::loadPaperCase("circle-1")}, testing::requestWith(pso));
  ConvergenceWidget w;
  w.setHistory(record.result.history, kDivergedScore, "itae");
  EXPECT_NE(dynamic_cast<const QwtLogScaleEngine*>(w.plot()->axisScaleEngine(QwtPlot::yLeft)), nullptr);
  const RenderSettings settings{QSize(800, 500), 96};
  w.resize(settings.logicalSize().toSize());
  const QImage image = QImage::fromData(renderPlot(*w.plot(), ImageFormat::Png, settings), "PNG");
  EXPECT_EQ(image.size(), QSize(800, 500));
  EXPECT_GT(pixelsNear(image, kCurveBlue, 20, image.rect()), 100);
  EXPECT_GT(pixelsNear(image, QColor(230, 120, 20), 30, image.rect()), 50);
}

}  // namespace
}  // namespace wmr::ui
