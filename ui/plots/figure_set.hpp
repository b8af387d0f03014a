#pragma once
// Every figure of a case, rendered to file contents: the run figures, the robot view at the final
// time (and N frames along the run), and the PSO convergence of a tuning run. Used by the
// headless mode; the GUI's export uses the same pieces.

#include <memory>
#include <string>
#include <vector>

#include <QByteArray>
#include <QColor>
#include <QString>

#include "io/report_io.hpp"
#include "plots/plot_exporter.hpp"
#include "study/study_report.hpp"

namespace wmr::ui {

class OffscreenArena;

struct FigureOptions {
  std::vector<ImageFormat> formats{ImageFormat::Png};
  RenderSettings render;
  std::size_t frames = 0;  ///< robot-view frames along the run (PNG), 0 for none
};

struct FigureFile {
  std::string name;    ///< file name, e.g. "circle-1-trajectory.png"
  QByteArray bytes;
  std::string figure;  ///< what it shows: a run figure's id ("trajectory", …), "robot", "frame" or "convergence"
  ImageFormat format = ImageFormat::Png;
  bool isFrame() const { return figure == "frame"; }
};

/// "<case>-<figure>.<ext>" for each run figure, "<case>-robot.<ext>", "<case>-frame-NNNN.png".
/// A baseline run, when given, is drawn as ghost curves under the case's own (the GUI's pinned run).
std::vector<FigureFile> renderCaseFigures(const CaseRun& result, const FigureOptions& options, OffscreenArena& arena,
                                          std::shared_ptr<const RunLog> baseline = nullptr);

/// A Monte Carlo evaluation's figures: "<case>-mc-trajectory", "-mc-position-error",
/// "-mc-orientation-error" (the nominal run, mc.log, over the population's band) and
/// "-mc-distribution".
std::vector<FigureFile> renderMonteCarloFigures(const MonteCarloCase& mc, const FigureOptions& options);

/// Every case of a run in one table, as the window's All cases dock shows it: "cases.<ext>" with,
/// per case, MSE x, y, θ (green at or below the paper's, dark red above), ITAE, the peaks |v|
/// and |ω| and the status. For two cases or more.
std::vector<FigureFile> renderCasesTable(const std::vector<CaseResult>& results, const FigureOptions& options);

/// Green where our MSE is at or below the paper's, dark red above: every table's colours.
QColor paperComparisonColour(double ours, double theirs);

/// A score in at most seven characters with three significant digits ("0.0573", "28.6",
/// "3.11e-4": below 0.001 always so), as the All cases table writes it.
QString compactScore(double value);

/// "<label>-convergence.<ext>".
std::vector<FigureFile> renderConvergence(const TuningRecord& record, const FigureOptions& options);

}  // namespace wmr::ui
