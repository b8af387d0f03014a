#pragma once
// The plot set: one widget per figure, each a QWidget owning a QwtPlot (PlotJuggler's pattern).
// The GUI shows these widgets; the headless mode renders the very same widgets to files. Their
// style is plot_style.hpp's, the study's other plots are study_plots.hpp's.

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include <QColor>
#include <QRectF>
#include <QSize>
#include <QString>
#include <QStringList>
#include <QWidget>
#include <qwt_interval.h>

#include "model/plant_settings.hpp"
#include "plots/run_series.hpp"
#include "study/monte_carlo.hpp"

class QwtPlot;
class QwtPlotCurve;
class QwtPlotIntervalCurve;
class QwtPlotItem;
class QwtPlotMarker;
class QwtPlotTextLabel;
class QwtPlotZoomer;

namespace wmr::ui {

/// One curve of a time-series figure.
struct CurveSpec {
  QString title;
  SampleValue y;
  QColor color;
  Qt::PenStyle style = Qt::SolidLine;
  bool right_axis = false;
  std::optional<BandSignal> band = std::nullopt;  ///< the Monte Carlo band drawn behind it, if any
};

/// A figure over a run: the trajectory (x-y) or a quantity against time.
struct FigureSpec {
  std::string id;  ///< file-name part: "trajectory", "position-error", …
  QString title, x_title, y_title, y2_title;
  std::vector<CurveSpec> curves;
  bool trajectory = false;  ///< x-y plot with equal axis scales and start markers
};

/// The run figures in the order they are rendered: trajectory, position-error, orientation-error,
/// velocity, torque, lyapunov.
const std::vector<FigureSpec>& runFigures();

class FigureWidget : public QWidget {
 public:
  explicit FigureWidget(const FigureSpec& spec, QWidget* parent = nullptr);
  ~FigureWidget() override;

  const FigureSpec& spec() const { return spec_; }
  QwtPlot* plot() const { return plot_; }
  /// Shows a run (replacing the previous one). A pinned baseline and hidden curves stay.
  void setRun(std::shared_ptr<const RunLog> log);
  /// The plant the next setRun's log ran on (docs/model.md §10) and the nominal robot: a figure
  /// draws the plant's levels of the signals it plots (PlantSettings::lines: the drives' ±τ_max,
  /// a module effect's), the torque plot with drive limits also the commanded torques, and with
  /// pose noise the trajectory the measured positions.
  void setPlant(const PlantSettings& plant, const RobotParams& nominal);
  /// A second run drawn as faint "ghost" curves under the current one (none: nullptr).
  void setBaseline(std::shared_ptr<const RunLog> log);
  /// A Monte Carlo evaluation drawn behind the run (none: nullptr): on time plots the p5–p95 band
  /// and the median of each curve that has one; on the trajectory the kept runs, faint, and the
  /// median path.
  void setUncertainty(std::shared_ptr<const MonteCarloResult> result);
  bool hasUncertainty() const { return uncertainty_ != nullptr; }
  /// The time cursor: a vertical line with the curves' values at t (the trajectory marks the
  /// robot and the reference at t); nullopt removes it.
  /// The time cursor at t_s (none: hidden). chosen_s is the time the user chose when the run
  /// ends before it: the values are the run's last sample's and the box says so.
  void setTimeCursor(std::optional<double> t_s, std::optional<double> chosen_s = {});
  std::optional<double> timeCursor() const { return cursor_t_; }
  /// The values the cursor label shows at t: one line per visible curve, with a baseline in
  /// view its value beside the run's ("v = 0.0937 | 0.0983"). On a plot too narrow for that the
  /// box shows them stacked instead (cursorText(false): the baseline's lines after the run's).
  QString cursorText() const;
  QString cursorText(bool side_by_side) const;
  /// Where the cursor's box was last painted, in the canvas's pixels (empty: not painted). Of
  /// the canvas's four corners it takes the one that covers the fewest curve pixels, and never
  /// the cursor's line, a start marker or the robot at t where another corner is free of them.
  QRectF cursorBox() const;

  /// The GUI's interaction (not used for files): wheel zoom, middle- or Ctrl-drag pan, rubber-band
  /// zoom with the left button, right click back to the whole run, a click on a legend entry
  /// hides its curve, Shift-click on a time plot moves the time cursor (the callback gets t).
  void enableInteraction(std::function<void(double)> on_time_picked = {});
  /// Back to the automatic ranges that cover the whole run (and the baseline).
  void resetZoom();
  /// True while the user has zoomed or panned away from the automatic ranges.
  bool isZoomed() const { return user_view_; }
  /// While held, runs keep the axes as they are (a waypoint being dragged stays under the mouse);
  /// the next run after the hold is fitted again.
  void holdView(bool hold) { view_held_ = hold; }
  /// The trajectory also covers this rectangle (with a margin): a user's waypoints, which the run
  /// may not reach. Empty: none. Takes effect with the next run.
  void setExtraBounds(const QRectF& bounds) { extra_bounds_ = bounds; }
  /// Titles of the curves hidden by a legend click.
  const std::set<QString>& hiddenCurves() const { return hidden_; }
  void setCurveHidden(const QString& title, bool hidden);
  /// Titles, axis titles and legend on or off (tests compare the two).
  void setTextVisible(bool visible);
  /// A small multiple: no texts, no axes, no legend; a trajectory keeps equal scales.
  void setCompact();
  /// For the trajectory: sets the axis ranges so that one metre is as long on both axes when the
  /// plot is rendered into a rectangle of this logical size, then replots. Others just replot.
  void prepareFor(const QSizeF& logical_size);

 protected:
  void resizeEvent(QResizeEvent* event) override;
  /// The canvas's resizes: a legend that wraps onto another row shrinks the canvas, not the plot.
  bool eventFilter(QObject* watched, QEvent* event) override;

 private:
  /// Makes the plot's items anew: the band, the baseline's and the run's, the cursor's.
  void rebuild();
  void clearItems();  ///< rebuild's first step: detaches the last items (all but the grid)
  /// A run's (or, `ghost`, the baseline's) paths, and for the run its start markers and measured positions.
  void addTrajectoryItems(const std::shared_ptr<const RunLog>& log, bool ghost);
  /// A run's (or, `ghost`, the baseline's) curves against time; for the run, the plant's levels.
  void addTimeItems(const std::shared_ptr<const RunLog>& log, bool ghost);
  void addEffectLines();  ///< the plant's levels (lines_) of the signals this figure plots
  void updateEffectLines();  ///< the levels' curves over log_'s time span, autoscaling by its signal
  void addCommandedTorques(const std::shared_ptr<const RunLog>& log);  ///< what the clamped drives were asked for
  void useCompactPens();     ///< setCompact()'s thin curves
  void applyHiddenCurves();  ///< hides the items hidden_ names, and marks their legend entries so
  void createCursor();  ///< the cursor's items, hidden, once per rebuild
  void updateCursor();  ///< moves them to cursor_t_ (or hides them)
  /// A sample's lines of the cursor box, each title with `suffix` (the run's: its visible curves).
  QStringList cursorLinesOf(const Sample& sample, bool baseline, const QString& suffix) const;
  void autoscale();
  QRectF dataBounds() const;  ///< trajectory: the paths of the run and the baseline

  FigureSpec spec_;
  bool view_held_ = false;
  QRectF extra_bounds_;
  QwtPlot* plot_;
  std::shared_ptr<const RunLog> log_, baseline_;
  std::shared_ptr<const MonteCarloResult> uncertainty_;
  void addUncertaintyItems();     ///< the band items, behind the runs (from rebuild)
  void updateUncertaintyData();   ///< puts uncertainty_'s data into them
  struct BandItems {
    bool built = false;
    std::vector<QwtPlotCurve*> kept;         ///< trajectory: the kept runs
    QwtPlotCurve* median_path = nullptr;     ///< trajectory: the medians' path
    struct Signal {
      BandSignal signal;
      QwtPlotIntervalCurve* area;
      QwtPlotCurve* median;
    };
    std::vector<Signal> bands;  ///< time plots
  };
  BandItems band_items_;  ///< owned by the plot
  std::vector<EffectLine> lines_;  ///< the plant's levels, of every signal
  struct LineItem {
    QwtPlotCurve* curve;  ///< owned by the plot
    std::size_t line;     ///< in lines_
    double sign;
  };
  std::vector<LineItem> line_items_;  ///< the levels this figure draws, for the current run
  bool clamped_ = false;           ///< the plant's drives clamp the torques
  bool measured_pose_ = false;     ///< the plant's sensors add noise to x or y
  bool plant_changed_ = false;          ///< since the last setRun: rebuild the items
  struct RunCurve {
    QwtPlotCurve* curve;
    SampleValue x, y;
  };
  std::vector<RunCurve> run_curves_;  ///< the current run's curves (not the baseline's)
  std::array<QwtPlotMarker*, 2> start_markers_{nullptr, nullptr};  ///< trajectory: reference, robot
  struct CursorItems {
    QwtPlotMarker* robot = nullptr;      ///< trajectory: the robot at t
    QwtPlotMarker* reference = nullptr;  ///< trajectory: the reference at t
    QwtPlotMarker* line = nullptr;       ///< time plots: the vertical line at t
    QwtPlotTextLabel* values = nullptr;  ///< the curves' values at t, in a corner box
  };
  CursorItems cursor_;  ///< owned by the plot; made by createCursor(), moved by updateCursor()
  bool compact_ = false;  ///< setCompact()
  struct FitKey {
    QRectF bounds;  ///< the paths' bounds the trajectory was fitted to (rounded out)
    QSize size;     ///< the plot's size then
    QSize canvas;   ///< its canvas's (smaller when the legend takes another row)
    QwtInterval x, y;  ///< the axes the fit left
    bool operator==(const FitKey&) const = default;
  };
  std::optional<FitKey> fitted_;  ///< the trajectory's last equal-scale fit on screen
  std::optional<double> cursor_t_;
  std::optional<double> chosen_t_;  ///< later than cursor_t_ when the run ends before the chosen time
  std::set<QString> hidden_;
  QwtPlotZoomer* zoomer_ = nullptr;
  QwtPlotZoomer* right_zoomer_ = nullptr;  ///< two-axis plots: zooms the right axis along
  bool user_view_ = false;
  bool interactive_ = false;
};

}  // namespace wmr::ui
