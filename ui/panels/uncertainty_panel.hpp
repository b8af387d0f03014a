#pragma once
// The Uncertainty panel (docs/model.md §11): which of the scenario's numbers are known only within
// a distribution, how many robots are sampled from them, with which seed and sampling. While it is
// on, every run is followed by the population's run on the workers, and the plots draw its p5–p95
// band behind the nominal curves; the Gains panel's scores show its p95 and divergence rate.

#include <optional>
#include <string>
#include <vector>

#include <QWidget>

#include "scenario/scenario.hpp"
#include "study/monte_carlo.hpp"

class QComboBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QSpinBox;
class QTableWidget;

namespace wmr::ui {

class DistributionWidget;

class UncertaintyPanel : public QWidget {
  Q_OBJECT

 public:
  explicit UncertaintyPanel(QWidget* parent = nullptr);

  /// Shows a scenario's uncertainty (no edited()); its keys fill the key lists.
  void setScenario(const Scenario& scenario);
  /// The uncertainty as the panel sets it: nullopt while the group is off or has no row.
  /// Throws std::invalid_argument naming the row for a number that does not parse.
  std::optional<UncertaintySettings> uncertainty() const;
  /// An error under the table (empty: none).
  void showError(const QString& message);
  /// "computing 64 robots …", "64 robots: 2 diverged", …
  void showStatus(const QString& message);
  /// The population's MSE histograms (none: hidden).
  void showDistribution(const MonteCarloResult* result);
  DistributionWidget* distribution() const { return distribution_; }

  QGroupBox* group() const { return group_; }
  QTableWidget* table() const { return table_; }
  QSpinBox* samplesBox() const { return samples_; }
  QPushButton* realisticButton() const { return realistic_; }
  QPushButton* addButton() const { return add_; }
  /// Sets row `row` (added when it is the row count): key, "relative"|"uniform"|"normal", and the
  /// values as typed ("0.2", "0.001 0.003", "0.05 -0.1 0.1").
  void setRow(int row, const QString& key, const QString& kind, const QString& values);

 Q_SIGNALS:
  void edited();

 private:
  void show(const std::optional<UncertaintySettings>& u);
  void addRow(const UncertainParameter& p);
  void relabel(int row);  ///< the values' tooltip for the row's distribution

  QGroupBox* group_ = nullptr;
  QSpinBox* samples_ = nullptr;
  QSpinBox* seed_ = nullptr;
  QComboBox* sampling_ = nullptr;
  QTableWidget* table_ = nullptr;
  QPushButton* add_ = nullptr;
  QPushButton* remove_ = nullptr;
  QPushButton* realistic_ = nullptr;
  QLabel* error_ = nullptr;
  QLabel* status_ = nullptr;
  DistributionWidget* distribution_ = nullptr;
  std::vector<std::string> keys_;
  std::optional<UncertaintySettings> shown_;  ///< as the scenario had it
  std::vector<UncertainParameter> originals_;  ///< per row made, the distribution it showed
  bool showing_ = false;  ///< true while show() fills the widgets: no edited()
};

}  // namespace wmr::ui
