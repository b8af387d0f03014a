#pragma once
// The study's plots beside the run figures: a Monte Carlo evaluation's score distribution, the
// optimiser's convergence and its live cloud of members.

#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include <QPointF>
#include <QString>
#include <QVector>
#include <QWidget>

#include "optim/pso.hpp"
#include "study/monte_carlo.hpp"

class QwtPlot;
class QwtPlotCurve;
class QwtPlotMarker;

namespace wmr::ui {

/// A Monte Carlo evaluation's scores: histograms of MSE x, y and θ over the runs that did not
/// diverge (logarithmic bins), each channel's p95 marked.
class DistributionWidget : public QWidget {
 public:
  explicit DistributionWidget(QWidget* parent = nullptr);
  ~DistributionWidget() override;
  void setResult(const MonteCarloResult& result);
  QwtPlot* plot() const { return plot_; }
  void setTextVisible(bool visible);

 private:
  QwtPlot* plot_;
  QString title_;
};

/// The PSO convergence figure (the paper's Fig. 4): best and mean fitness per iteration, log scale.
class ConvergenceWidget : public QWidget {
 public:
  explicit ConvergenceWidget(QWidget* parent = nullptr);
  ~ConvergenceWidget() override;
  QwtPlot* plot() const { return plot_; }
  /// iterations' best and mean fitness; values at or above infeasible_from (diverged) are left out.
  void setHistory(const std::vector<OptimiserIteration>& history, double infeasible_from, const QString& objective);
  /// The optimiser the history comes from (a name of optimisers()): "PSO convergence" and "mean of
  /// the swarm" for pso, "cmaes convergence" and "mean of the population" for another.
  void setOptimiser(const std::string& name);
  void setTextVisible(bool visible);

 private:
  QwtPlot* plot_;
  QString y_title_ = "fitness";
  QString title_ = "PSO convergence";
  QString mean_label_ = "mean of the swarm";
};

/// The optimiser's members on two of the tuned parameters inside their search box, the best so
/// far as a red star: the live particle cloud of the PSO panel.
class CloudWidget : public QWidget {
 public:
  explicit CloudWidget(QWidget* parent = nullptr);
  ~CloudWidget() override;
  QwtPlot* plot() const { return plot_; }
  /// The two parameters' names and search boxes.
  void setAxes(const QString& x_title, double x_lower, double x_upper, const QString& y_title, double y_lower,
               double y_upper);
  void setCloud(const QVector<QPointF>& members, std::optional<QPointF> best);
  std::size_t points() const;  ///< members drawn

 private:
  QwtPlot* plot_;
  QwtPlotCurve* members_;
  QwtPlotMarker* best_;
};

}  // namespace wmr::ui
