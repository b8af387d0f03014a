#pragma once
// The Gains panel: a slider and a spin box per controller parameter (the slider on a log scale
// where its range spans two decades or more), reset, pin as baseline, and the live scores of the
// run on screen beside the paper's and the baseline's.

#include <array>
#include <optional>

#include <QWidget>

#include "control/controller_params.hpp"
#include "control/controller_type.hpp"
#include "scenario/case_run.hpp"
#include "study/monte_carlo.hpp"

class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTableWidget;
class QTableWidgetItem;

namespace wmr::ui {

/// Maps a slider position 0 … kSteps onto [lower, upper], linearly or logarithmically.
struct SliderScale {
  static constexpr int kSteps = 1000;
  double lower = 0.0, upper = 1.0;
  bool log = false;
  /// Log when lower > 0 and upper / lower ≥ 100.
  static SliderScale forRange(double lower, double upper);
  double valueAt(int position) const;
  int positionOf(double value) const;  ///< clamped to the ends
};

class GainsPanel : public QWidget {
  Q_OBJECT

 public:
  explicit GainsPanel(QWidget* parent = nullptr);

  /// Shows these values (no paramsChanged).
  void setParams(const ControllerParams& params);
  /// The values in use: exactly those set, or the slider's value, or what was typed. A spin box
  /// shows them rounded to its 5 decimals, but a PSO result applied here is used to the last bit.
  ControllerParams params() const;
  /// Enables the rows the controller reads; λ and μ are shown for fopid only.
  void setController(const ControllerType& controller);
  /// The scores table's rows and columns.
  enum ScoreRow { kMseX, kMseY, kMseTheta, kItae, kPeakV, kPeakOmega, kPeakTau, kSaturated, kDiverged, kScoreRows };
  enum ScoreColumn { kThisRun, kPaper, kBaseline, kDelta, kP95, kScoreColumns };
  /// The scores of the run on screen (nullptr: none yet), the paper's and the baseline's, and the
  /// difference against the baseline in % (green where this run's is lower). The baseline's two
  /// columns are shown only while one is pinned.
  void showScores(const CaseRun* run, const CaseRun* baseline);
  /// The p95 column: the population's p95 of each score and its divergence rate; none: "–", or
  /// "…" while `pending` (the population is being simulated). Shown only with a population.
  void showPopulation(const MonteCarloResult* mc, bool pending);

  QSlider* slider(std::size_t i) const { return rows_[i].slider; }
  QDoubleSpinBox* spinBox(std::size_t i) const { return rows_[i].spin; }
  const SliderScale& scale(std::size_t i) const { return rows_[i].scale; }
  QPushButton* pinButton() const { return pin_; }
  QTableWidget* scores() const { return scores_; }

 Q_SIGNALS:
  void paramsChanged();
  void resetRequested();
  void pinRequested();
  void unpinRequested();

 private:
  QTableWidgetItem* setScore(int row, int column, const QString& text);  ///< right-aligned
  struct Row {
    QLabel* label = nullptr;
    QSlider* slider = nullptr;
    QDoubleSpinBox* spin = nullptr;
    QLabel* range = nullptr;
    SliderScale scale;
  };
  std::array<Row, ControllerParams::kCount> rows_;
  ControllerParams values_;
  QPushButton* pin_ = nullptr;
  QPushButton* unpin_ = nullptr;
  QTableWidget* scores_ = nullptr;
};

}  // namespace wmr::ui
