#include "headless_run.hpp"

#include <filesystem>
#include <ostream>
#include <set>
#include <stdexcept>

#include "arena/offscreen_renderer.hpp"
#include "common/demand.hpp"
#include "plots/comparison_widget.hpp"
#include "plots/figure_set.hpp"
#include "plots/plot_exporter.hpp"

namespace wmr {

namespace {

ui::FigureOptions figureOptions(const FigureRequest& request) {
  ui::FigureOptions options;
  options.formats.clear();
  for (const std::string& f : request.formats) {
    // The parser let only these three through.
    WMR_DEMAND(f == "png" || f == "svg" || f == "pdf");
    options.formats.push_back(f == "png" ? ui::ImageFormat::Png : f == "svg" ? ui::ImageFormat::Svg : ui::ImageFormat::Pdf);
  }
  options.render.size = QSize(request.width_px, request.height_px);
  options.render.dpi = request.dpi;
  options.frames = request.frames;
  return options;
}

/// Moves rendered figures into files; report.md embeds each figure in the first format asked for
/// (robot-view frames are never embedded).
void take(std::vector<ui::FigureFile> figures, ui::ImageFormat embedded_format, std::vector<ExtraFile>& files,
          std::vector<std::string>& embedded) {
  for (ui::FigureFile& f : figures) {
    if (f.format == embedded_format && !f.isFrame()) embedded.push_back(f.name);
    files.push_back({std::move(f.name), f.bytes.toStdString()});
  }
}

/// Every figure of the run, rendered into memory (nothing is written until the report is).
std::vector<ExtraFile> renderFigures(const std::vector<CaseResult>& results, const FigureRequest& request,
                                     ReportFigures& embedded) {
  const ui::FigureOptions options = figureOptions(request);
  ui::OffscreenArena arena(request.width_px, request.height_px);
  std::vector<ExtraFile> files;
  for (std::size_t i = 0; i < results.size(); ++i) {
    embedded.per_case.emplace_back();
    take(ui::renderCaseFigures(results[i], options, arena), options.formats.front(), files, embedded.per_case.back());
    const auto& t = results[i].tuning;
    if (t && (i == 0 || results[i - 1].tuning != t))
      take(ui::renderConvergence(*t, options), options.formats.front(), files, embedded.convergence);
  }
  return files;
}

/// The overlay figures of a comparison, "<case>-compare-<figure>.<ext>".
std::vector<ExtraFile> renderComparisonFigures(const std::vector<ComparisonCase>& cases, const FigureRequest& request,
                                               std::vector<std::vector<std::string>>& embedded) {
  const ui::FigureOptions options = figureOptions(request);
  std::vector<ExtraFile> files;
  for (const ComparisonCase& c : cases) {
    embedded.emplace_back();
    std::vector<ui::LabelledRun> runs;
    for (const CaseResult& r : c.runs)
      runs.push_back({QString::fromStdString(r.scenario.controllerName()), std::make_shared<const RunLog>(r.log)});
    for (const auto kind : {ui::ComparisonKind::Trajectory, ui::ComparisonKind::PositionError,
                            ui::ComparisonKind::OrientationError}) {
      ui::ComparisonWidget widget(kind);
      widget.setRuns(runs);
      widget.prepareFor(options.render.logicalSize());
      for (std::size_t i = 0; i < options.formats.size(); ++i) {
        const std::string name = c.name + "-" + ui::comparisonId(kind) + "." + ui::formatExtension(options.formats[i]);
        if (i == 0) embedded.back().push_back(name);
        files.push_back({name, ui::renderPlot(*widget.plot(), options.formats[i], options.render).toStdString()});
      }
    }
  }
  return files;
}

}  // namespace

HeadlessRun::HeadlessRun(const CommandLine& command_line, const ScenarioCatalog& catalog, std::string version,
                         std::ostream& table, std::ostream& progress, bool progress_is_terminal)
    : cl_(command_line),
      catalog_(catalog),
      version_(std::move(version)),
      table_(table),
      progress_(progress),
      progress_is_terminal_(progress_is_terminal) {}

std::vector<Scenario> HeadlessRun::scenarios() const {
  std::vector<Scenario> scenarios;
  const std::vector<std::string> requested = cl_.scenarios.empty() ? std::vector<std::string>{"paper"} : cl_.scenarios;
  std::set<std::string> names, renamed;
  for (const std::string& r : requested) {
    for (Scenario& s : catalog_.resolve(r)) {
      if (!names.insert(s.name).second) throw std::invalid_argument("--scenario: the case '" + s.name + "' is given twice");
      const std::string given = s.name;
      applyOverrides(s, cl_.overrides);
      // Names are file names (NAME.csv, NAME-trajectory.png): two cases of one name would overwrite each other.
      if (!renamed.insert(s.name).second)
        throw std::invalid_argument("--set: two cases would both be named '" + s.name + "' (" + given +
                                    " among them), and would write the same files");
      scenarios.push_back(std::move(s));
    }
  }
  return scenarios;
}

void HeadlessRun::checkOutputFolder() const {
  const std::filesystem::path probe = std::filesystem::path(cl_.out_dir) / ".wmr-tuner-write-test";
  writeOutputs(cl_.out_dir, {{probe, ""}});
  std::filesystem::remove(probe);
}

int HeadlessRun::run(std::stop_token stop) {
  const std::vector<Scenario> cases = scenarios();
  checkOutputFolder();
  const int code = cl_.compare.empty() ? report(cases, stop) : compare(cases, stop);
  if (!interrupted_) return code;
  progress_ << "wmr-tuner: interrupted; the " << (cl_.compare.empty() ? "report holds the best gains found so far"
                                                                      : "comparison holds the cases finished so far")
            << '\n';
  return 130;
}

int HeadlessRun::report(const std::vector<Scenario>& scenarios, std::stop_token stop) {
  std::vector<CaseResult> results;
  if (cl_.tune) {
    // A stop request ends the tuning cleanly: the best gains so far still make a report.
    results = tuneCases(scenarios, cl_.tuning, progress_, progress_is_terminal_, stop);
    interrupted_ = stop.stop_requested();  // the report holds the best so far; rendering and writing go on
  } else {
    for (const Scenario& s : scenarios) results.emplace_back(runCase(s));
  }
  ReportFigures embedded;
  const std::vector<ExtraFile> figures =
      cl_.figures.enabled ? renderFigures(results, cl_.figures, embedded) : std::vector<ExtraFile>{};
  return writeHeadlessReport(results, cl_.out_dir, version_, table_, figures, embedded);
}

int HeadlessRun::compare(const std::vector<Scenario>& scenarios, std::stop_token stop) {
  const std::vector<ComparisonCase> cases = compareControllers(scenarios, cl_.compare, cl_.tune ? &cl_.tuning : nullptr,
                                                               progress_, progress_is_terminal_, stop);
  interrupted_ = stop.stop_requested();
  std::vector<std::vector<std::string>> embedded;
  const std::vector<ExtraFile> figures =
      cl_.figures.enabled ? renderComparisonFigures(cases, cl_.figures, embedded) : std::vector<ExtraFile>{};
  return writeComparisonReport(cases, cl_.out_dir, version_, table_, figures, embedded);
}

}  // namespace wmr
