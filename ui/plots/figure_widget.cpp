#include "plots/figure_widget.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <QLayout>
#include <QVBoxLayout>
#include <QResizeEvent>
#include <qwt_legend.h>
#include <qwt_legend_label.h>
#include <qwt_picker_machine.h>
#include <qwt_plot_panner.h>
#include <qwt_plot_picker.h>
#include <qwt_plot_textlabel.h>
#include <qwt_plot_zoomer.h>
#include <qwt_plot.h>
#include <qwt_plot_canvas.h>
#include <qwt_plot_curve.h>
#include <qwt_plot_intervalcurve.h>
#include <qwt_plot_marker.h>
#include <qwt_symbol.h>
#include <qwt_text.h>

#include "plots/cursor_box.hpp"
#include "plots/plot_items.hpp"
#include "plots/plot_style.hpp"

namespace wmr::ui {

namespace {
using namespace sample_value;

const QColor kCursorColour(200, 30, 30);
}  // namespace

const std::vector<FigureSpec>& runFigures() {
  // Immutable after first use; built on demand because QColor/QString need no QApplication.
  static const std::vector<FigureSpec> figures = {
      {"trajectory", "Trajectory", "x [m]", "y [m]", "",
       {{"reference", nullptr, kBlack, Qt::DashLine}, {"robot", nullptr, kBlue, Qt::SolidLine}}, true},
      {"position-error", "Position tracking error", "t [s]", "error [m]", "",
       {{"x_r − x", errorX, kBlue, Qt::SolidLine, false, BandSignal::ErrorX},
        {"y_r − y", errorY, kOrange, Qt::DashLine, false, BandSignal::ErrorY}},
       false},
      {"orientation-error", "Orientation error", "t [s]", "e3 [rad]", "",
       {{"e3 = θ_r − θ", errorTheta, kBlue, Qt::SolidLine, false, BandSignal::E3}}, false},
      {"velocity", "Linear and angular velocity", "t [s]", "v [m/s]", "ω [rad/s]",
       {{"v", sample_value::v, kBlue, Qt::SolidLine, false, BandSignal::V},
        {"v_c (commanded)", vCmd, kLightBlue, Qt::DashLine},
        {"ω", omega, kOrange, Qt::SolidLine, true, BandSignal::Omega},
        {"ω_c (commanded)", omegaCmd, kLightOrange, Qt::DashLine, true}},
       false},
      {"torque", "Wheel torques", "t [s]", "τ [N·m]", "",
       {{"τ_r (right)", tauR, kBlue, Qt::SolidLine, false, BandSignal::TauR},
        {"τ_l (left)", tauL, kOrange, Qt::DashLine, false, BandSignal::TauL}},
       false},
      {"lyapunov", "Lyapunov function V*", "t [s]", "V* [m²]", "", {{"V*", lyapunov, kBlack, Qt::SolidLine}}, false},
  };
  return figures;
}

FigureWidget::FigureWidget(const FigureSpec& spec, QWidget* parent) : QWidget(parent), spec_(spec) {
  auto* layout = new QVBoxLayout(this);
  layout->setContentsMargins(0, 0, 0, 0);
  plot_ = new QwtPlot(this);
  layout->addWidget(plot_);
  styleFigure(plot_);
  const bool two_axes = !spec_.y2_title.isEmpty();
  plot_->enableAxis(QwtPlot::yRight, two_axes);
  setTexts(plot_, spec_.title, spec_.x_title, spec_.y_title, spec_.y2_title, true);
  if (spec_.trajectory) plot_->canvas()->installEventFilter(this);
}

FigureWidget::~FigureWidget() = default;

void FigureWidget::setRun(std::shared_ptr<const RunLog> log) {
  const bool same_items = log_ && log && !run_curves_.empty() && !plant_changed_;
  plant_changed_ = false;
  log_ = std::move(log);
  if (!same_items) return rebuild();
  // The fast path of a slider move: the same curves get the new run's data; no item or legend
  // entry is made or destroyed.
  const std::shared_ptr<const RunColumns> columns = RunColumns::of(log_);
  for (const RunCurve& c : run_curves_) c.curve->setData(new RunSeries(columns, log_, c.x, c.y));
  if (cursor_.values) static_cast<CursorBox*>(cursor_.values)->invalidate();  // the curves' cells
  if (!log_->samples.empty() && start_markers_[0] && start_markers_[1]) {
    const Sample& first = log_->samples.front();
    start_markers_[0]->setValue(first.x_r, first.y_r);
    start_markers_[1]->setValue(first.x, first.y);
  }
  updateEffectLines();
  updateCursor();
  autoscale();
}

void FigureWidget::setBaseline(std::shared_ptr<const RunLog> log) {
  baseline_ = std::move(log);
  rebuild();
}

void FigureWidget::setPlant(const PlantSettings& plant, const RobotParams& nominal) {
  std::vector<EffectLine> lines = plant.lines(nominal);
  // A level that is no number draws nothing (and would make every run look like another plant's).
  std::erase_if(lines, [](const EffectLine& line) { return !std::isfinite(line.value); });
  const bool clamped = plant.actuator.has_value();
  const bool measured = plant.sensing && (plant.sensing->noise_x_m > 0.0 || plant.sensing->noise_y_m > 0.0);
  // Other items than the last run's: the next setRun builds them anew.
  if (lines != lines_ || clamped != clamped_ || measured != measured_pose_) plant_changed_ = true;
  lines_ = std::move(lines);
  clamped_ = clamped;
  measured_pose_ = measured;
}

void FigureWidget::setUncertainty(std::shared_ptr<const MonteCarloResult> result) {
  // The fast path of a slider move with the Uncertainty panel on: a population of the same size
  // gets its data put into the same items; no item or legend entry is made or destroyed.
  const bool same_items = uncertainty_ && result && band_items_.built && result->size() == uncertainty_->size() &&
                          result->kept.size() == uncertainty_->kept.size() && !result->band.empty();
  uncertainty_ = std::move(result);
  if (!same_items) return rebuild();
  if (cursor_.values) static_cast<CursorBox*>(cursor_.values)->invalidate();
  updateUncertaintyData();
  autoscale();
}

namespace {
/// Qwt makes an item's legend entry when it is attached; this takes it out again where `shown` is false.
void showInLegend(QwtPlot* plot, QwtPlotItem* item, bool shown) {
  if (shown) return;
  item->detach();
  item->setItemAttribute(QwtPlotItem::Legend, false);
  item->attach(plot);
}
}  // namespace

void FigureWidget::addUncertaintyItems() {
  band_items_ = {};
  if (!uncertainty_ || uncertainty_->band.empty()) return;
  const MonteCarloResult& mc = *uncertainty_;
  const QString robots = QString::number(mc.size()) + " sampled robots";
  if (spec_.trajectory) {
    // A band has no natural shape in the plane: the kept runs, faint, and the path of the
    // per-time medians of x and y.
    for (std::size_t i = 0; i < mc.kept.size(); ++i) {
      QwtPlotCurve* c = addCurve(plot_, i == 0 ? QString("%1 of %2").arg(mc.kept.size()).arg(robots) : QString("sampled robot"),
                                 new QwtPointSeriesData(), QColor(31, 78, 156, 40), Qt::SolidLine);
      showInLegend(plot_, c, i == 0);
      c->setZ(c->z() - 2);
      band_items_.kept.push_back(c);
    }
    QwtPlotCurve* m = addCurve(plot_, "median of " + robots, new QwtPointSeriesData(), QColor(20, 120, 60), Qt::DotLine);
    m->setPen(QPen(QColor(20, 120, 60), 1.5, Qt::DotLine));
    m->setZ(m->z() - 1);
    band_items_.median_path = m;
  } else {
    bool first = true;
    for (const CurveSpec& c : spec_.curves) {
      if (!c.band) continue;
      const int axis = c.right_axis ? QwtPlot::yRight : QwtPlot::yLeft;
      QColor fill = c.color;
      fill.setAlpha(55);
      auto* area = new QwtPlotIntervalCurve(first ? "p5–p95 of " + robots : c.title + " p5–p95");
      area->setPen(QPen(Qt::NoPen));
      area->setBrush(fill);
      area->setStyle(QwtPlotIntervalCurve::Tube);
      area->setYAxis(axis);
      area->setZ(5);
      area->setItemAttribute(QwtPlotItem::Legend, first);
      area->attach(plot_);
      QColor line = c.color;
      line.setAlpha(170);
      QwtPlotCurve* m = addCurve(plot_, first ? QString("median") : c.title + " median", new QwtPointSeriesData(), line,
                                 Qt::DotLine, axis);
      m->setPen(QPen(line, 1.2, Qt::DotLine));
      m->setZ(6);
      showInLegend(plot_, m, first);
      band_items_.bands.push_back({*c.band, area, m});
      first = false;
    }
  }
  band_items_.built = true;
  updateUncertaintyData();
}

void FigureWidget::updateUncertaintyData() {
  const MonteCarloResult& mc = *uncertainty_;
  const Band& band = mc.band;
  for (std::size_t i = 0; i < band_items_.kept.size() && i < mc.kept.size(); ++i)
    band_items_.kept[i]->setData(  // shares the result's log (aliasing), no copy
        new RunSeries(std::shared_ptr<const RunLog>(uncertainty_, &mc.kept[i]), sample_value::x, sample_value::y));
  if (band_items_.median_path) {
    QVector<QPointF> median;
    median.reserve(static_cast<int>(band.t.size()));
    const auto& mx = band.mid(BandSignal::X);
    const auto& my = band.mid(BandSignal::Y);
    for (std::size_t k = 0; k < band.t.size(); ++k) median.append({mx[k], my[k]});
    band_items_.median_path->setSamples(median);
  }
  for (const BandItems::Signal& b : band_items_.bands) {
    const auto& lo = band.low(b.signal);
    const auto& mid = band.mid(b.signal);
    const auto& hi = band.high(b.signal);
    QVector<QwtIntervalSample> interval;
    QVector<QPointF> median;
    interval.reserve(static_cast<int>(band.t.size()));
    median.reserve(static_cast<int>(band.t.size()));
    for (std::size_t k = 0; k < band.t.size(); ++k) {
      interval.append(QwtIntervalSample(band.t[k], lo[k], hi[k]));
      median.append({band.t[k], mid[k]});
    }
    b.area->setSamples(interval);
    b.median->setSamples(median);
  }
}

namespace {
/// The baseline's one legend entry: every ghost curve hides and shows with it, so that a pinned
/// run adds one entry to a legend instead of one per curve.
const QString kBaselineEntry = "baseline (faded)";

bool isGhost(const QString& title) { return title.endsWith(" (baseline)"); }

/// A curve's colour and title among a run's items: the baseline's ghost is faded and named so.
QColor runColour(const CurveSpec& c, bool ghost) {
  QColor colour = c.color;
  if (ghost) colour.setAlpha(90);
  return colour;
}
QString runTitle(const CurveSpec& c, bool ghost) { return ghost ? c.title + " (baseline)" : c.title; }
}  // namespace

void FigureWidget::rebuild() {
  clearItems();
  addUncertaintyItems();
  // The baseline first, so that the current run is drawn over its ghost.
  for (const bool ghost : {true, false}) {
    const std::shared_ptr<const RunLog>& log = ghost ? baseline_ : log_;
    if (!log) continue;
    if (spec_.trajectory)
      addTrajectoryItems(log, ghost);
    else
      addTimeItems(log, ghost);
  }
  if (baseline_) (new LegendEntry(kBaselineEntry, QColor(90, 90, 90, 110)))->attach(plot_);
  if (compact_) useCompactPens();
  applyHiddenCurves();
  createCursor();
  updateCursor();
  autoscale();
}

void FigureWidget::clearItems() {
  plot_->detachItems(kLegendEntryRtti, true);
  plot_->detachItems(QwtPlotItem::Rtti_PlotIntervalCurve, true);
  plot_->detachItems(QwtPlotItem::Rtti_PlotCurve, true);
  plot_->detachItems(QwtPlotItem::Rtti_PlotMarker, true);
  plot_->detachItems(QwtPlotItem::Rtti_PlotTextLabel, true);
  run_curves_.clear();
  line_items_.clear();
  cursor_ = {};
  start_markers_ = {nullptr, nullptr};
}

void FigureWidget::addTrajectoryItems(const std::shared_ptr<const RunLog>& log, bool ghost) {
  const SampleValue xs[2] = {xRef, sample_value::x}, ys[2] = {yRef, sample_value::y};
  for (std::size_t i = 0; i < 2; ++i) {
    QwtPlotCurve* curve = addCurve(plot_, runTitle(spec_.curves[i], ghost), new RunSeries(RunColumns::of(log), log, xs[i], ys[i]),
                                   runColour(spec_.curves[i], ghost), spec_.curves[i].style);
    if (!ghost) run_curves_.push_back({curve, xs[i], ys[i]});
    showInLegend(plot_, curve, !ghost);
  }
  if (!ghost && !log->samples.empty()) {
    const Sample& first = log->samples.front();
    const auto marker = [&](double mx, double my, QwtSymbol::Style style, const QColor& color, const QString& label) {
      auto* m = new QwtPlotMarker(label);
      m->setSymbol(new QwtSymbol(style, QBrush(color), QPen(Qt::black, 1.0), QSize(10, 10)));
      m->setValue(mx, my);
      m->setItemAttribute(QwtPlotItem::Legend, true);
      m->attach(plot_);
      return m;
    };
    start_markers_[0] = marker(first.x_r, first.y_r, QwtSymbol::Rect, kGrey, "reference start");
    start_markers_[1] = marker(first.x, first.y, QwtSymbol::Ellipse, kBlue, "robot start");
  }
  if (!ghost && measured_pose_) {
    // What the controller saw: the noisy positions, as dots under the true path.
    QwtPlotCurve* measured = addCurve(plot_, "robot (measured)",
                                      new RunSeries(RunColumns::of(log), log, sample_value::xMeasured, sample_value::yMeasured),
                                      QColor(31, 78, 156, 110), Qt::NoPen);
    measured->setStyle(QwtPlotCurve::Dots);
    measured->setPen(QPen(QColor(31, 78, 156, 110), 3.0));
    measured->setZ(measured->z() - 1);
    run_curves_.push_back({measured, sample_value::xMeasured, sample_value::yMeasured});
  }
}

void FigureWidget::addTimeItems(const std::shared_ptr<const RunLog>& log, bool ghost) {
  for (const CurveSpec& c : spec_.curves) {
    QwtPlotCurve* curve = addCurve(plot_, runTitle(c, ghost), new RunSeries(RunColumns::of(log), log, time, c.y),
                                   runColour(c, ghost), c.style, c.right_axis ? QwtPlot::yRight : QwtPlot::yLeft);
    if (!ghost) run_curves_.push_back({curve, time, c.y});
    showInLegend(plot_, curve, !ghost);
  }
  if (ghost || log->samples.empty()) return;
  addEffectLines();
  const bool torques = std::any_of(spec_.curves.begin(), spec_.curves.end(),
                                   [](const CurveSpec& c) { return c.band == BandSignal::TauR; });
  if (clamped_ && torques) addCommandedTorques(log);
}

namespace {
/// The title of a level's mirror at −value (no legend entry of its own: it goes with the level's).
const QString kNegativeLine = " (negative)";

/// The curves' signals a line of `signal` bounds.
bool bounds(EffectLine::Signal signal, std::optional<BandSignal> curve) {
  switch (signal) {
    case EffectLine::Signal::WheelTorques: return curve == BandSignal::TauR || curve == BandSignal::TauL;
    case EffectLine::Signal::Speed: return curve == BandSignal::V;
    case EffectLine::Signal::YawRate: return curve == BandSignal::Omega;
  }
  return false;
}
}  // namespace

void FigureWidget::addEffectLines() {
  // Each level over the run, as a curve (so that the axis can show it), on the axis of the curves
  // it bounds; a figure that plots none of its signal draws none.
  static const QColor kLineColours[] = {QColor(190, 30, 30), QColor(120, 40, 160), QColor(20, 130, 90), QColor(150, 100, 0)};
  line_items_.clear();
  std::size_t drawn = 0;
  for (std::size_t i = 0; i < lines_.size(); ++i) {
    const EffectLine& line = lines_[i];
    const auto bounded = std::find_if(spec_.curves.begin(), spec_.curves.end(),
                                      [&](const CurveSpec& c) { return bounds(line.signal, c.band); });
    if (bounded == spec_.curves.end()) continue;
    const QColor colour = kLineColours[drawn++ % std::size(kLineColours)];
    for (const double sign : {1.0, -1.0}) {
      if (sign < 0.0 && !line.both_signs) break;
      auto* curve = new QwtPlotCurve(QString::fromStdString(line.label) + (sign > 0 ? "" : kNegativeLine));
      curve->setPen(QPen(colour, 1.5, Qt::DotLine));
      curve->setYAxis(bounded->right_axis ? QwtPlot::yRight : QwtPlot::yLeft);
      curve->setItemAttribute(QwtPlotItem::Legend, sign > 0);
      curve->setLegendAttribute(QwtPlotCurve::LegendShowLine, true);
      curve->attach(plot_);
      line_items_.push_back({curve, i, sign});
    }
  }
  updateEffectLines();
}

void FigureWidget::updateEffectLines() {
  if (line_items_.empty() || !log_ || log_->samples.empty()) return;
  // Over this run's time, and widening the axis only where this run's signal comes near the level
  // (a quarter of it): far below, it would flatten the signal into a line; the legend and the
  // scores still say. The drives' peak counts what the controller asked for, which the clamp cut.
  const double t0 = log_->samples.front().t, t1 = log_->samples.back().t;
  for (const LineItem& item : line_items_) {
    const EffectLine& line = lines_[item.line];
    std::vector<SampleValue> signal;  // the values of the curves it bounds
    for (const CurveSpec& c : spec_.curves)
      if (bounds(line.signal, c.band)) signal.push_back(c.y);
    if (line.signal == EffectLine::Signal::WheelTorques)
      signal.insert(signal.end(), {sample_value::tauRCommanded, sample_value::tauLCommanded});
    double peak = 0.0;
    for (const Sample& k : log_->samples)
      for (const SampleValue value : signal) peak = std::max(peak, std::abs(value(k)));
    item.curve->setSamples(QVector<QPointF>{{t0, item.sign * line.value}, {t1, item.sign * line.value}});
    item.curve->setItemAttribute(QwtPlotItem::AutoScale, peak >= 0.25 * std::abs(line.value));
  }
}

void FigureWidget::addCommandedTorques(const std::shared_ptr<const RunLog>& log) {
  const SampleValue commanded[2] = {sample_value::tauRCommanded, sample_value::tauLCommanded};
  const char* names[2] = {"τ_r commanded", "τ_l commanded"};
  const QColor colours[2] = {QColor(31, 78, 156, 100), QColor(230, 120, 20, 100)};
  for (int i = 0; i < 2; ++i) {
    QwtPlotCurve* c = addCurve(plot_, names[i], new RunSeries(RunColumns::of(log), log, time, commanded[i]), colours[i], Qt::DotLine);
    c->setPen(QPen(colours[i], 1.0, Qt::DotLine));
    c->setZ(c->z() - 1);
    run_curves_.push_back({c, time, commanded[i]});
  }
}

void FigureWidget::useCompactPens() {
  // A small multiple: one-pixel plain lines, which the raster engine draws without its path
  // stroker (several times faster than 2-pixel antialiased ones, dashes included)
  for (QwtPlotItem* item : plot_->itemList(QwtPlotItem::Rtti_PlotCurve)) {
    auto* curve = static_cast<QwtPlotCurve*>(item);
    curve->setRenderHint(QwtPlotItem::RenderAntialiased, false);
    QPen pen = curve->pen();
    pen.setWidthF(1.0);
    curve->setPen(pen);
  }
}

void FigureWidget::applyHiddenCurves() {
  auto* legend = qobject_cast<QwtLegend*>(plot_->legend());
  // A legend entry takes the focus by a click, never by Tab: Tab walked into every entry of every
  // plot (issue 27) on its way from one panel to the next.
  if (legend)
    for (QWidget* w : legend->findChildren<QWidget*>())
      if (w->focusPolicy() & Qt::TabFocus) w->setFocusPolicy(Qt::ClickFocus);
  const bool baseline_hidden = hidden_.count(kBaselineEntry) != 0;
  for (QwtPlotItem* item : plot_->itemList()) {
    QString title = item->title().text();
    if (title.endsWith(kNegativeLine)) title.chop(kNegativeLine.size());  // hidden with its level's entry
    const bool hide = hidden_.count(title) != 0 || (baseline_hidden && isGhost(title));
    item->setVisible(!hide);
    if (legend)
      if (auto* label = qobject_cast<QwtLegendLabel*>(legend->legendWidget(plot_->itemToInfo(item)))) {
        label->setChecked(hide);
        // A hidden curve's entry is greyed out, not only drawn pressed (which reads as "on").
        QPalette palette = label->palette();
        const QColor text = hide ? QColor(150, 150, 150) : legend->palette().color(QPalette::WindowText);
        palette.setColor(QPalette::WindowText, text);
        palette.setColor(QPalette::Text, text);
        label->setPalette(palette);
      }
  }
}

namespace {
/// The sample at or just after t (the last one past the end).
const Sample* sampleAt(const RunLog* log, double t) {
  if (!log || log->samples.empty()) return nullptr;
  const auto it = std::lower_bound(log->samples.begin(), log->samples.end(), t - 1e-9,
                                   [](const Sample& s, double value) { return s.t < value; });
  return it == log->samples.end() ? &log->samples.back() : &*it;
}

QString valueText(double v) { return QString::number(v, 'g', 4); }

/// A curve's name without its explanation: "v_c (commanded)" → "v_c", "e3 = θ_r − θ" → "e3".
QString shortTitle(const QString& title) {
  QString t = title;
  for (const QString& cut : {QString(" ("), QString(" = ")}) {
    const int at = t.indexOf(cut);
    if (at > 0) t = t.left(at);
  }
  return t;
}
}  // namespace

void FigureWidget::setTimeCursor(std::optional<double> t_s, std::optional<double> chosen_s) {
  cursor_t_ = t_s;
  chosen_t_ = t_s && chosen_s && *chosen_s > *t_s + 1e-9 ? chosen_s : std::nullopt;
  updateCursor();  // moves the cursor's items: playback replots each plot once per frame, nothing is rebuilt
  plot_->replot();
}

QString FigureWidget::cursorText() const { return cursorText(true); }

QString FigureWidget::cursorText(bool side_by_side) const {
  if (!cursor_t_) return {};
  QStringList lines{chosen_t_ ? QString("t = %1 s, end (%2 s kept)").arg(*cursor_t_, 0, 'f', 2).arg(*chosen_t_, 0, 'f', 2)
                              : QString("t = %1 s").arg(*cursor_t_, 0, 'f', 2)};
  const Sample* s = sampleAt(log_.get(), *cursor_t_);
  const Sample* b = hidden_.count(kBaselineEntry) == 0 ? sampleAt(baseline_.get(), *cursor_t_) : nullptr;
  if (s == nullptr && b == nullptr) return lines.join('\n');
  // The reference is the same for both runs unless the case's was changed since the pin: named once.
  const bool same_reference = s != nullptr && b != nullptr && b->x_r == s->x_r && b->y_r == s->y_r;
  if (b != nullptr && s != nullptr && !side_by_side) {
    // Stacked: the run's lines, then the baseline's, each named so (for a plot too narrow for
    // the two values side by side).
    QStringList run = cursorLinesOf(*s, false, QString()), base = cursorLinesOf(*b, true, " (baseline)");
    if (spec_.trajectory && same_reference) base.removeLast();  // its "ref." line
    return (lines + run + base).join('\n');
  }
  // With a baseline in view each line holds both values, "run | baseline", so that the box is as
  // tall as without one.
  if (b != nullptr) lines.front() += s != nullptr ? " (run | baseline)" : " (baseline)";
  // A run's curve hidden by its legend entry shows "–" where its value was; the baseline's stays.
  const auto both = [&](const auto& text_of, bool run_shown) {
    const QString run = s != nullptr && run_shown ? text_of(*s) : QString("–");
    if (s == nullptr) return text_of(*b);
    return b != nullptr ? run + " | " + text_of(*b) : run;
  };
  if (spec_.trajectory) {
    lines << "robot " + both([](const Sample& x) { return valueText(x.x) + ", " + valueText(x.y); }, true);
    const auto reference = [](const Sample& x) { return valueText(x.x_r) + ", " + valueText(x.y_r); };
    lines << "ref. " + (same_reference ? reference(*s) : both(reference, true));
  } else {
    for (const CurveSpec& c : spec_.curves) {
      const bool run_shown = hidden_.count(c.title) == 0;
      if (run_shown || b != nullptr)
        lines << shortTitle(c.title) + " = " + both([&](const Sample& x) { return valueText(c.y(x)); }, run_shown);
    }
  }
  return lines.join('\n');
}

QStringList FigureWidget::cursorLinesOf(const Sample& x, bool baseline, const QString& suffix) const {
  QStringList lines;
  if (spec_.trajectory) {
    lines << "robot" + suffix + " " + valueText(x.x) + ", " + valueText(x.y);
    lines << "ref." + suffix + " " + valueText(x.x_r) + ", " + valueText(x.y_r);
  } else {
    for (const CurveSpec& c : spec_.curves)
      if (baseline || hidden_.count(c.title) == 0) lines << shortTitle(c.title) + suffix + " = " + valueText(c.y(x));
  }
  return lines;
}

QRectF FigureWidget::cursorBox() const {
  return cursor_.values && cursor_.values->isVisible() ? static_cast<const CursorBox*>(cursor_.values)->lastBox() : QRectF();
}

void FigureWidget::createCursor() {
  // These markers have no legend entry: the legend stays the run's curves. They are made once per
  // set of curves and only moved (updateCursor) while the time changes.
  const auto attach = [this](QwtPlotItem* item, double z) {
    item->setZ(z);
    item->setVisible(false);
    item->attach(plot_);
  };
  if (spec_.trajectory) {
    for (const bool robot : {true, false}) {
      auto* m = new QwtPlotMarker(robot ? "robot at t" : "reference at t");
      m->setSymbol(new QwtSymbol(robot ? QwtSymbol::Ellipse : QwtSymbol::Rect, QBrush(robot ? kCursorColour : Qt::white),
                                 QPen(kCursorColour, 2.0), QSize(11, 11)));
      attach(m, 1000);
      (robot ? cursor_.robot : cursor_.reference) = m;
    }
  } else {
    cursor_.line = new QwtPlotMarker("time cursor");
    cursor_.line->setLineStyle(QwtPlotMarker::VLine);
    cursor_.line->setLinePen(QPen(kCursorColour, 1.0, Qt::SolidLine));
    attach(cursor_.line, 1000);
  }
  cursor_.values = new CursorBox();
  cursor_.values->setMargin(4);
  attach(cursor_.values, 1001);
}

void FigureWidget::updateCursor() {
  const Sample* s = cursor_t_ ? sampleAt(log_.get(), *cursor_t_) : nullptr;
  const bool shown = cursor_t_.has_value() && (!spec_.trajectory || s != nullptr);
  for (QwtPlotItem* item : {static_cast<QwtPlotItem*>(cursor_.robot), static_cast<QwtPlotItem*>(cursor_.reference),
                            static_cast<QwtPlotItem*>(cursor_.line), static_cast<QwtPlotItem*>(cursor_.values)})
    if (item) item->setVisible(shown);
  if (!shown || !cursor_.values) return;
  // The box's texts, in the order tried: the values side by side at 9 and 8 pt, the same with
  // "run | baseline" on a line of its own, stacked at 8 pt, the second at 7 pt (CursorBox draws
  // the first that fits the canvas, else the one that overflows it least).
  const auto styled = [](const QString& text, int points) {
    QwtText label(text);
    label.setColor(kCursorColour);
    label.setBackgroundBrush(QColor(255, 255, 255, 220));
    label.setFont(QFont("DejaVu Sans", points));
    label.setBorderRadius(3.0);
    label.setBorderPen(QPen(kCursorColour, 0.5));
    return label;
  };
  const QString side_by_side = cursorText(true), stacked = cursorText(false);
  std::vector<QwtText> variants{styled(side_by_side, 9), styled(side_by_side, 8)};
  if (stacked != side_by_side) {
    // The header is the widest line side by side: on a line of its own it may let that fit.
    QString split = side_by_side;
    split.replace(" (run | baseline)\n", "\nrun | baseline\n");
    variants.push_back(styled(split, 8));
    variants.push_back(styled(stacked, 8));
    variants.push_back(styled(split, 7));  // the last resort of a very small plot
  }
  const QwtText label = variants.front();
  // The box goes in the corner that hides the least (CursorBox); when several hide nothing, the
  // top corner away from the cursor (the trajectory: the corner opposite the robot).
  const QwtInterval shown_x = plot_->axisInterval(QwtPlot::xBottom);
  const auto far_side = [&](double x) { return x > shown_x.minValue() + 0.5 * shown_x.width() ? Qt::AlignLeft : Qt::AlignRight; };
  const auto other = [](Qt::Alignment a, Qt::Alignment one, Qt::Alignment two) { return a == one ? two : one; };
  Qt::Alignment h = Qt::AlignRight, v = Qt::AlignTop;
  if (spec_.trajectory) {
    cursor_.robot->setValue(s->x, s->y);
    cursor_.reference->setValue(s->x_r, s->y_r);
    const QwtInterval shown_y = plot_->axisInterval(QwtPlot::yLeft);
    h = far_side(s->x);
    v = s->y > shown_y.minValue() + 0.5 * shown_y.width() ? Qt::AlignBottom : Qt::AlignTop;
  } else {
    cursor_.line->setXValue(*cursor_t_);
    h = far_side(*cursor_t_);
  }
  const Qt::Alignment h2 = other(h, Qt::AlignLeft, Qt::AlignRight), v2 = other(v, Qt::AlignTop, Qt::AlignBottom);
  static_cast<CursorBox*>(cursor_.values)->setPreference({h | v, h | v2, h2 | v, h2 | v2});
  static_cast<CursorBox*>(cursor_.values)->setVariants(std::move(variants));
  cursor_.values->setText(label);
}

void FigureWidget::enableInteraction(std::function<void(double)> on_time_picked) {
  if (interactive_) return;
  interactive_ = true;
  QWidget* canvas = plot_->canvas();
  new Magnifier(canvas, [this] { user_view_ = true; });
  for (const auto& [button, modifiers] : {std::pair{Qt::MiddleButton, Qt::KeyboardModifiers(Qt::NoModifier)},
                                          std::pair{Qt::LeftButton, Qt::KeyboardModifiers(Qt::ControlModifier)}}) {
    auto* panner = new QwtPlotPanner(canvas);
    panner->setMouseButton(button, modifiers);
    connect(panner, &QwtPanner::panned, this, [this](int, int) { user_view_ = true; });
  }
  zoomer_ = new QwtPlotZoomer(QwtPlot::xBottom, QwtPlot::yLeft, canvas);
  zoomer_->setRubberBandPen(QPen(QColor(31, 78, 156), 1.0, Qt::DashLine));
  zoomer_->setTrackerMode(QwtPicker::AlwaysOff);
  if (!spec_.y2_title.isEmpty()) {
    // A second zoomer on the same mouse strokes zooms the right axis along (no band of its own).
    right_zoomer_ = new QwtPlotZoomer(QwtPlot::xBottom, QwtPlot::yRight, canvas);
    right_zoomer_->setRubberBand(QwtPicker::NoRubberBand);
    right_zoomer_->setTrackerMode(QwtPicker::AlwaysOff);
  }
  // A right click goes to the zoom base, which is the automatic view: the whole run.
  connect(zoomer_, &QwtPlotZoomer::zoomed, this, [this](const QRectF&) {
    if (zoomer_->zoomRectIndex() == 0)
      resetZoom();
    else
      user_view_ = true;
  });
  if (on_time_picked && !spec_.trajectory) {
    auto* picker = new QwtPlotPicker(QwtPlot::xBottom, QwtPlot::yLeft, QwtPicker::NoRubberBand, QwtPicker::AlwaysOff, canvas);
    picker->setStateMachine(new QwtPickerClickPointMachine());
    picker->setMousePattern(QwtEventPattern::MouseSelect1, Qt::LeftButton, Qt::ShiftModifier);
    connect(picker, qOverload<const QPointF&>(&QwtPlotPicker::selected), this,
            [on_time_picked](const QPointF& p) { on_time_picked(p.x()); });
  }
  auto* legend = new QwtLegend();
  legend->setDefaultItemMode(QwtLegendData::Checkable);
  legend->setMaxColumns(4);
  legend->setToolTip("Click an entry to hide or show its curve");
  // Tight rows: in a laptop's narrow plot three rows of entries fit without a scroll bar.
  if (QLayout* rows = legend->contentsWidget()->layout()) {
    rows->setSpacing(0);
    rows->setContentsMargins(0, 0, 0, 0);
  }
  plot_->insertLegend(legend, QwtPlot::BottomLegend);
  useScreenFonts(*plot_);
  connect(legend, &QwtLegend::checked, this, [this](const QVariant& info, bool on, int) {
    if (QwtPlotItem* item = plot_->infoToItem(info)) setCurveHidden(item->title().text(), on);
  });
  rebuild();
}

void FigureWidget::setCurveHidden(const QString& title, bool hidden) {
  if (hidden)
    hidden_.insert(title);
  else
    hidden_.erase(title);
  rebuild();
}

QRectF FigureWidget::dataBounds() const {
  QRectF bounds;
  for (const std::shared_ptr<const RunLog>* log : {&log_, &baseline_})
    if (*log && !(*log)->samples.empty()) {
      // The run's columns have the ranges already (made for its curves).
      const std::shared_ptr<const RunColumns> c = RunColumns::of(*log);
      const auto [x0, x1] = c->range(sample_value::x);
      const auto [y0, y1] = c->range(sample_value::y);
      const auto [xr0, xr1] = c->range(sample_value::xRef);
      const auto [yr0, yr1] = c->range(sample_value::yRef);
      const QRectF path(QPointF(std::min(x0, xr0), std::min(y0, yr0)), QPointF(std::max(x1, xr1), std::max(y1, yr1)));
      bounds = bounds.isNull() ? path : bounds.united(path);
    }
  if (uncertainty_)
    for (const RunLog& log : uncertainty_->kept)
      if (!log.samples.empty()) bounds = bounds.isNull() ? pathBounds(log) : bounds.united(pathBounds(log));
  // A user's waypoints are in view with their handles, also those the run does not reach.
  if (!extra_bounds_.isNull() && !bounds.isNull()) {
    const double margin = 0.04 * std::max(extra_bounds_.width(), extra_bounds_.height());
    bounds = bounds.united(extra_bounds_.adjusted(-margin, -margin, margin, margin));
  }
  return bounds;
}

void FigureWidget::resetZoom() {
  user_view_ = false;
  fitted_.reset();  // fitted again, whatever the last fit was
  autoscale();
}

void FigureWidget::autoscale() {
  if (view_held_) {
    plot_->replot();  // the axes stay, the curves are the new run's (a waypoint being dragged)
    return;
  }
  if (!user_view_) {
    if (spec_.trajectory && (interactive_ || compact_) && (log_ || baseline_)) {
      // The paths' bounds, widened to a step of about a fiftieth of their extent: a slider step
      // that moves the path by less keeps the axes exactly (their tick labels, measured and laid
      // out again on every change of a scale, and the fit's two layout rounds are skipped).
      const QRectF paths = dataBounds();
      if (!paths.isNull()) {
        const double q = std::pow(10.0, std::floor(std::log10(std::max({paths.width(), paths.height(), 0.1}) / 50.0)));
        const QRectF bounds(QPointF(std::floor(paths.left() / q) * q, std::floor(paths.top() / q) * q),
                            QPointF(std::ceil(paths.right() / q) * q, std::ceil(paths.bottom() / q) * q));
        const auto now = [&] {
          return FitKey{bounds, plot_->size(), plot_->canvas()->size(), plot_->axisInterval(QwtPlot::xBottom),
                        plot_->axisInterval(QwtPlot::yLeft)};
        };
        if (fitted_ != now()) {
          fitEqualScalesOnScreen(*plot_, bounds);
          fitted_ = now();  // what the fit left: another change of the axes (a zoom) makes the next call fit again
        }
      }
    } else {
      for (const int axis : {QwtPlot::xBottom, QwtPlot::yLeft, QwtPlot::yRight}) plot_->setAxisAutoScale(axis, true);
    }
  }
  plot_->replot();
  if (!user_view_)
    for (QwtPlotZoomer* z : {zoomer_, right_zoomer_})
      if (z) z->setZoomBase(false);
}

void FigureWidget::resizeEvent(QResizeEvent* event) {
  QWidget::resizeEvent(event);
  if (spec_.trajectory && (interactive_ || compact_) && !user_view_) autoscale();
}

bool FigureWidget::eventFilter(QObject* watched, QEvent* event) {
  // The legend is laid out after the curves are attached (a pinned baseline adds an entry, and a
  // row): the canvas changes size with no resize of the plot, and the fit must follow it.
  // Only a change of its height: the width follows the y axis's tick labels, which the fit's own
  // two rounds settle (fitting on each would chase them back and forth).
  if (event->type() == QEvent::Resize && plot_ && watched == plot_->canvas() && spec_.trajectory &&
      (interactive_ || compact_) && !user_view_ && fitted_) {
    const auto* resize = static_cast<QResizeEvent*>(event);
    if (resize->size().height() != fitted_->canvas.height())
      QMetaObject::invokeMethod(this, [this] { autoscale(); }, Qt::QueuedConnection);
  }
  return QWidget::eventFilter(watched, event);
}

void FigureWidget::setTextVisible(bool visible) {
  fitted_.reset();  // another layout: the trajectory's equal scales are fitted again
  setTexts(plot_, spec_.title, spec_.x_title, spec_.y_title, spec_.y2_title, visible);
}

void FigureWidget::setCompact() {
  compact_ = true;
  setTextVisible(false);  // forgets the trajectory's fit too
  for (const int axis : {QwtPlot::xBottom, QwtPlot::yLeft, QwtPlot::yRight}) plot_->enableAxis(axis, false);
}

void FigureWidget::prepareFor(const QSizeF& logical_size) {
  fitted_.reset();  // a file's layout: the window's fit is made again next time
  resize(logical_size.toSize());
  if (spec_.trajectory) {
    const QRectF bounds = dataBounds();
    if (!bounds.isNull()) fitEqualScales(*plot_, bounds, logical_size);
  }
  plot_->replot();
}

}  // namespace wmr::ui
