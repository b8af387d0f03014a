#include "plots/figure_set.hpp"

#include <QPainter>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>

#include <qwt_plot.h>

#include "arena/arena_scene.hpp"
#include "arena/offscreen_renderer.hpp"
#include "plots/figure_widget.hpp"
#include "plots/image_document.hpp"
#include "plots/study_plots.hpp"

namespace wmr::ui {

std::vector<FigureFile> renderCaseFigures(const CaseRun& result, const FigureOptions& options, OffscreenArena& arena,
                                          std::shared_ptr<const RunLog> baseline) {
  std::vector<FigureFile> files;
  const std::string& name = result.scenario.name;
  auto log = std::make_shared<const RunLog>(result.log);
  for (const FigureSpec& spec : runFigures()) {
    FigureWidget widget(spec);
    widget.setPlant(result.scenario.plant, result.scenario.robot);
    widget.setRun(log);
    if (baseline) widget.setBaseline(baseline);
    widget.prepareFor(options.render.logicalSize());
    for (const ImageFormat f : options.formats)
      files.push_back({name + "-" + spec.id + "." + formatExtension(f), renderPlot(*widget.plot(), f, options.render), spec.id, f});
  }
  if (log->samples.empty()) return files;
  const ArenaView view = ArenaView::fitting(*log, options.render.size.width(), options.render.size.height());
  const QImage final_view = arena.render(buildArena(*log, log->samples.size() - 1, result.scenario.robot, view), view);
  for (const ImageFormat f : options.formats)
    files.push_back({name + "-robot." + formatExtension(f), renderImage(final_view, f, options.render.dpi), "robot", f});
  for (std::size_t i = 0; i < options.frames; ++i) {
    const std::size_t last = log->samples.size() - 1;
    const std::size_t k = options.frames == 1 ? last : i * last / (options.frames - 1);
    char suffix[32];
    std::snprintf(suffix, sizeof suffix, "-frame-%04zu.png", i + 1);
    const QImage frame = arena.render(buildArena(*log, k, result.scenario.robot, view), view);
    files.push_back({name + suffix, renderImage(frame, ImageFormat::Png, options.render.dpi), "frame", ImageFormat::Png});
  }
  return files;
}

std::vector<FigureFile> renderMonteCarloFigures(const MonteCarloCase& mc, const FigureOptions& options) {
  std::vector<FigureFile> files;
  const std::string& name = mc.scenario.name;
  // The nominal run drawn over the band (simulated here only when the caller has no log of it).
  const std::shared_ptr<const RunLog> log = mc.log ? mc.log : std::make_shared<const RunLog>(runCase(mc.scenario).log);
  auto result = std::make_shared<const MonteCarloResult>(mc.result);
  for (const FigureSpec& spec : runFigures()) {
    if (spec.id != "trajectory" && spec.id != "position-error" && spec.id != "orientation-error") continue;
    FigureWidget widget(spec);
    widget.setPlant(mc.scenario.plant, mc.scenario.robot);
    widget.setUncertainty(result);
    widget.setRun(log);
    widget.prepareFor(options.render.logicalSize());
    for (const ImageFormat f : options.formats)
      files.push_back({name + "-mc-" + spec.id + "." + formatExtension(f), renderPlot(*widget.plot(), f, options.render),
                       "mc-" + spec.id, f});
  }
  DistributionWidget distribution;
  distribution.setResult(mc.result);
  distribution.resize(options.render.logicalSize().toSize());
  distribution.plot()->replot();
  for (const ImageFormat f : options.formats)
    files.push_back({name + "-mc-distribution." + formatExtension(f), renderPlot(*distribution.plot(), f, options.render),
                     "mc-distribution", f});
  return files;
}

std::vector<FigureFile> renderConvergence(const TuningRecord& record, const FigureOptions& options) {
  ConvergenceWidget widget;
  widget.setOptimiser(record.request.optimiser);
  widget.setHistory(record.result.history, kDivergedScore, QString::fromStdString(record.request.tuning.objective));
  widget.resize(options.render.logicalSize().toSize());
  widget.plot()->replot();
  std::vector<FigureFile> files;
  for (const ImageFormat f : options.formats)
    files.push_back(
        {record.label + "-convergence." + formatExtension(f), renderPlot(*widget.plot(), f, options.render), "convergence", f});
  return files;
}

QColor paperComparisonColour(double ours, double theirs) { return ours <= theirs ? QColor(0, 120, 40) : QColor(170, 30, 30); }

QString compactScore(double value) {
  // Below 0.001 always as a power of ten, so that a column does not mix "0.00019" and "2.64e-4";
  // three significant digits either way ("3.75e-4" is seven characters).
  const auto shortExponent = [](QString t) { return t.replace("e-0", "e-").replace("e+0", "e+"); };
  if (value != 0.0 && std::abs(value) < 1e-3) return shortExponent(QString::number(value, 'e', 2));
  QString text = shortExponent(QString::number(value, 'g', 3));
  if (text.size() > 7) text = shortExponent(QString::number(value, 'e', 2));
  return text;
}

std::vector<FigureFile> renderCasesTable(const std::vector<CaseResult>& results, const FigureOptions& options) {
  std::vector<FigureFile> files;
  if (results.size() < 2) return files;
  // Drawn at 96 dpi logical units on an image of the figures' pixel size, so that the text keeps
  // its point size at any resolution.
  const QSize size = options.render.size;
  const double scale = options.render.dpi / 96.0;
  QImage image(size, QImage::Format_ARGB32);
  image.fill(Qt::white);
  QPainter p(&image);
  p.setRenderHint(QPainter::Antialiasing);
  p.setRenderHint(QPainter::TextAntialiasing);
  p.scale(scale, scale);
  const double width = size.width() / scale;
  const QStringList headers{"case", "MSE x", "MSE y", "MSE θ", "ITAE", "|v| max", "|ω| max", "status"};
  const double row_h = 26, top = 56, left = 24, column = (width - 2 * left) / static_cast<double>(headers.size());
  QFont heading("DejaVu Sans", 12, QFont::Bold), text("DejaVu Sans", 10), bold("DejaVu Sans", 10, QFont::Bold);
  p.setFont(heading);
  const bool same_gains = std::all_of(results.begin(), results.end(), [&](const CaseResult& r) {
    return r.scenario.gains == results.front().scenario.gains && r.scenario.controller == results.front().scenario.controller;
  });
  p.drawText(QRectF(left, 12, width - 2 * left, 30), Qt::AlignLeft | Qt::AlignVCenter,
             same_gains ? QString("All cases — %1 with the same gains").arg(QString::fromStdString(results.front().scenario.controllerName()))
                        : QString("All cases — each with its own gains (report.json has them)"));
  p.setFont(bold);
  for (int c = 0; c < headers.size(); ++c)
    p.drawText(QRectF(left + c * column, top, column - 6, row_h), (c == 0 ? Qt::AlignLeft : Qt::AlignRight) | Qt::AlignVCenter, headers[c]);
  p.setPen(QPen(QColor(120, 120, 120), 1.0));
  p.drawLine(QPointF(left, top + row_h), QPointF(width - left, top + row_h));
  p.setFont(text);
  for (std::size_t i = 0; i < results.size(); ++i) {
    const CaseResult& r = results[i];
    const bool ok = r.summary.status == RunStatus::Ok;
    const TrackingMetrics& m = r.summary.metrics;
    const double y = top + row_h * static_cast<double>(i + 1) + 4;
    const double values[] = {m.mse_x, m.mse_y, m.mse_theta, m.itae, m.peak_v, m.peak_omega};
    const std::optional<ChannelValues>& paper = r.scenario.paper_mse;
    p.setPen(Qt::black);
    p.drawText(QRectF(left, y, column - 6, row_h), Qt::AlignLeft | Qt::AlignVCenter, QString::fromStdString(r.scenario.name));
    for (int c = 0; c < 6; ++c) {
      QColor colour = Qt::black;
      if (ok && paper && c < 3) {
        colour = paperComparisonColour(values[c], (*paper)[static_cast<std::size_t>(c)]);
      }
      p.setPen(colour);
      p.drawText(QRectF(left + (c + 1) * column, y, column - 6, row_h), Qt::AlignRight | Qt::AlignVCenter,
                 ok ? compactScore(values[c]) : QString("–"));
    }
    p.setPen(ok ? QColor(Qt::black) : QColor(170, 30, 30));
    p.drawText(QRectF(left + 7 * column, y, column - 6, row_h), Qt::AlignRight | Qt::AlignVCenter,
               ok ? QString("ok") : QString("diverged at %1 s").arg(r.summary.diverged_at_s.value_or(0.0), 0, 'f', 1));
  }
  p.setPen(QColor(110, 110, 110));
  p.drawText(QRectF(left, top + row_h * static_cast<double>(results.size() + 1) + 14, width - 2 * left, 40),
             Qt::AlignLeft | Qt::TextWordWrap,
             "MSE x, y [m²], θ [rad²]: green at or below the paper's, dark red above; |v| [m/s] and |ω| [rad/s]: the "
             "largest over the samples (docs/model.md §7).");
  p.end();
  for (const ImageFormat f : options.formats)
    files.push_back({"cases." + formatExtension(f), renderImage(image, f, options.render.dpi), "cases", f});
  return files;
}

}  // namespace wmr::ui
