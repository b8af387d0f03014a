#pragma once
// Figures that overlay several runs of one case (a controller comparison, the paper's Table 3):
// the trajectories, the position error |p_r − p| and the orientation error, one curve per run.

#include <memory>
#include <string>
#include <vector>

#include <QString>
#include <QWidget>

#include "sim/run_log.hpp"

class QwtPlot;

namespace wmr::ui {

enum class ComparisonKind { Trajectory, PositionError, OrientationError };
std::string comparisonId(ComparisonKind kind);  ///< "compare-trajectory", …

struct LabelledRun {
  QString label;
  std::shared_ptr<const RunLog> log;
};

class ComparisonWidget : public QWidget {
 public:
  explicit ComparisonWidget(ComparisonKind kind, QWidget* parent = nullptr);
  ~ComparisonWidget() override;
  QwtPlot* plot() const { return plot_; }
  void setRuns(const std::vector<LabelledRun>& runs);
  /// Equal scales for the trajectory at this logical size; replots.
  void prepareFor(const QSizeF& logical_size);

 private:
  ComparisonKind kind_;
  QwtPlot* plot_;
  std::vector<LabelledRun> runs_;
};

}  // namespace wmr::ui
