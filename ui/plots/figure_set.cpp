#include "plots/figure_set.hpp"

#include <cstdio>
#include <memory>

#include <qwt_plot.h>

#include "arena/arena_scene.hpp"
#include "arena/offscreen_renderer.hpp"
#include "plots/figure_widget.hpp"
#include "plots/image_document.hpp"

namespace wmr::ui {

std::vector<FigureFile> renderCaseFigures(const CaseRun& result, const FigureOptions& options, OffscreenArena& arena,
                                          std::shared_ptr<const RunLog> baseline) {
  std::vector<FigureFile> files;
  const std::string& name = result.scenario.name;
  auto log = std::make_shared<const RunLog>(result.log);
  for (const FigureSpec& spec : runFigures()) {
    FigureWidget widget(spec);
    widget.setPlant(result.scenario.plant);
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
    widget.setPlant(mc.scenario.plant);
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

}  // namespace wmr::ui
