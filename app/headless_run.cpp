#include "headless_run.hpp"

#include <filesystem>
#include <ostream>
#include <set>
#include <stdexcept>

#include "arena/offscreen_renderer.hpp"
#include "common/demand.hpp"
#include "io/output_folder.hpp"
#include "plots/comparison_widget.hpp"
#include "plots/figure_set.hpp"
#include "plots/plot_exporter.hpp"
#include "study/monte_carlo.hpp"
#include "study/population.hpp"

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
  // The six-case table (or of however many cases ran), as the window's All cases dock has it.
  std::vector<std::string> not_embedded;
  take(ui::renderCasesTable(results, options), options.formats.front(), files, not_embedded);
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
  // Before minutes of tuning, and creating nothing: the folder is made whole at the end.
  (void)wmr::checkOutputFolder(cl_.out_dir);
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
  // Uncertainty is checked before minutes of tuning: a case without one, or a sample that is no
  // valid robot, is one line now.
  if (cl_.monte_carlo || cl_.tuning.tuning.robust.on())
    for (const Scenario& s : scenarios) {
      if (!s.uncertainty)
        throw std::invalid_argument(std::string(cl_.monte_carlo ? "--monte-carlo" : "--robust") + ": the case " + s.name +
                                    " has no uncertainty to sample (the scenario's \"uncertainty\", --uncertainty or --uncertain)");
      // Every population the run will draw, drawn once now (their scenarios are then dropped).
      if (cl_.monte_carlo) (void)samplePopulation(s, cl_.monte_carlo, s.uncertainty->seed);
      if (cl_.tuning.tuning.robust.on()) {
        (void)samplePopulation(s, cl_.tuning.tuning.robust.samples, s.uncertainty->seed);
        (void)samplePopulation(s, cl_.validation_samples, s.uncertainty->seed + 1);
      }
    }
  std::vector<CaseResult> results;
  std::vector<RobustValidation> validation;
  if (cl_.tune) {
    // A stop request ends the tuning cleanly: the best gains so far still make a report.
    if (cl_.tuning.tuning.robust.on())
      progress_ << "tuning against " << cl_.tuning.tuning.robust.samples << " sampled robots ("
                << robustText(cl_.tuning.tuning.robust) << ")\n";
    results = tuneCases(scenarios, cl_.tuning, progress_, progress_is_terminal_, stop);
    if (cl_.tuning.tuning.robust.on() && !stop.stop_requested()) validation = validateRobust(scenarios, results, stop);
    interrupted_ = stop.stop_requested();  // the report holds the best so far; rendering and writing go on
  } else {
    for (const Scenario& s : scenarios) results.emplace_back(runCase(s));
  }
  ReportFigures embedded;
  std::vector<ExtraFile> files =
      cl_.figures.enabled ? renderFigures(results, cl_.figures, embedded) : std::vector<ExtraFile>{};
  if (!validation.empty()) {
    files.push_back({"robust.json", robustJson(validation, version_).dump(2) + "\n"});
    files.push_back({"robust.md", robustMarkdown(validation, version_)});
  }
  std::string mc_table;
  if (cl_.monte_carlo && !interrupted_) mc_table = monteCarlo(results, files, stop);
  const int code = writeHeadlessReport(results, cl_.out_dir, version_, table_, files, embedded);
  if (!mc_table.empty()) table_ << "\n" << mc_table;
  if (!validation.empty()) table_ << "\n" << robustTable(validation);
  return code;
}

std::vector<RobustValidation> HeadlessRun::validateRobust(const std::vector<Scenario>& scenarios,
                                                          const std::vector<CaseResult>& robust, std::stop_token stop) {
  TuningRequest nominal_request = cl_.tuning;
  nominal_request.tuning.robust = RobustOptions{};
  progress_ << "tuning on the nominal robot, for comparison\n";
  const std::vector<CaseResult> nominal = tuneCases(scenarios, nominal_request, progress_, progress_is_terminal_, stop);
  std::vector<RobustValidation> out;
  if (stop.stop_requested() || nominal.size() != robust.size()) return out;
  MonteCarloOptions options;
  options.threads = cl_.tuning.pso.threads;
  options.band = false;
  for (std::size_t i = 0; i < scenarios.size(); ++i) {
    const Scenario& s = scenarios[i];
    // A fresh population: another seed than the K robots the tuning scored.
    const std::uint64_t seed = s.uncertainty->seed + 1;
    progress_ << s.name << ": both gain sets on " << cl_.validation_samples << " fresh sampled robots\n";
    const Population fresh = samplePopulation(s, cl_.validation_samples, seed);
    RobustValidation v;
    v.name = s.name;
    v.nominal_record = nominal[i].tuning;
    v.robust_record = robust[i].tuning;
    for (const bool is_robust : {false, true}) {
      const CaseResult& r = is_robust ? robust[i] : nominal[i];
      MonteCarloCase& c = is_robust ? v.robust : v.nominal;
      c.scenario = r.scenario;
      c.nominal = r.summary;
      c.seed = seed;
      c.result = runMonteCarlo(fresh, r.scenario.params(), options, stop);
    }
    if (stop.stop_requested()) break;
    out.push_back(std::move(v));
  }
  return out;
}

std::string HeadlessRun::monteCarlo(const std::vector<CaseResult>& results, std::vector<ExtraFile>& files,
                                    std::stop_token stop) {
  std::vector<MonteCarloCase> cases;
  MonteCarloOptions options;
  options.threads = cl_.tuning.pso.threads;
  options.band = cl_.figures.enabled;
  options.kept_runs = cl_.figures.enabled ? 32 : 0;
  for (const CaseResult& r : results) {
    if (stop.stop_requested()) break;
    const Population population = samplePopulation(r.scenario, cl_.monte_carlo, r.scenario.uncertainty->seed);
    MonteCarloCase c = monteCarloCaseOf(r, std::make_shared<const RunLog>(r.log),
                                        runMonteCarlo(population, r.scenario.params(), options, stop), population.seed);
    if (c.result.cancelled) break;
    files.push_back({r.scenario.name + "-mc.csv", monteCarloCsv(c.result)});
    cases.push_back(std::move(c));
  }
  if (cases.empty()) return {};
  std::vector<std::vector<std::string>> embedded;
  if (cl_.figures.enabled) {
    const ui::FigureOptions options_fig = figureOptions(cl_.figures);
    for (const MonteCarloCase& c : cases) {
      embedded.emplace_back();
      for (ui::FigureFile& f : ui::renderMonteCarloFigures(c, options_fig)) {
        if (f.format == options_fig.formats.front()) embedded.back().push_back(f.name);
        files.push_back({std::move(f.name), f.bytes.toStdString()});
      }
    }
  }
  files.push_back({"monte-carlo.json", monteCarloJson(cases, version_).dump(2) + "\n"});
  files.push_back({"monte-carlo.md", monteCarloMarkdown(cases, version_, embedded)});
  return monteCarloTable(cases);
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
