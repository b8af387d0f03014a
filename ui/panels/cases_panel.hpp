#pragma once
// All six cases at once (issue 15): the gains on the sliders scored on every built-in case, in one
// table and a small multiple of the trajectories, updated live like the case on screen. The panel
// only shows runs: RunCoordinator runs each case (with the window's controller, gains and
// fractional orders and the case's own robot, reference, start, timing and plant) while the
// panel's dock is in view.

#include <memory>
#include <string>
#include <vector>

#include <QWidget>

#include "scenario/scenario.hpp"
#include "workers/simulation_worker.hpp"

class QTableWidget;
class QLabel;

namespace wmr::ui {

class FigureWidget;

class CasesPanel : public QWidget {
  Q_OBJECT

 public:
  enum Column { kMseX, kMseY, kMseTheta, kItae, kPeakV, kPeakOmega, kStatus, kColumns };

  /// One row and one small trajectory per case, in this order.
  CasesPanel(std::vector<Scenario> cases, QWidget* parent = nullptr);

  /// A score as its cell shows it: three significant digits in at most seven characters
  /// ("0.0573", "28.6", "3.1e-4"); the exact value is in the cell's tooltip.
  static QString cellText(double value);
  /// Row `row` shows this run of its case, or why the case could not be run.
  void showResult(int row, const CaseRunPtr& result);
  void showFailure(int row, const QString& message);

  QTableWidget* table() const { return table_; }
  const std::vector<FigureWidget*>& trajectories() const { return trajectories_; }
  /// The results on screen, one per case (null until its first run).
  const std::vector<CaseRunPtr>& results() const { return results_; }
  /// Rows refreshed so far (for tests and the benchmark).
  std::size_t rowsShown() const { return rows_shown_; }

 Q_SIGNALS:
  /// A case's row and trajectory show a new run.
  void rowShown(int row);

 private:
  std::vector<Scenario> cases_;
  std::vector<CaseRunPtr> results_;
  std::vector<FigureWidget*> trajectories_;
  QTableWidget* table_;
  std::size_t rows_shown_ = 0;
};

}  // namespace wmr::ui
