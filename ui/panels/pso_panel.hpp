#pragma once
// The PSO panel: preset and options, the parameters to tune and their bounds, the objective, the
// cases tuned jointly with the current one, seed and threads; Start/Stop; progress with
// iteration, evaluations, best fitness and ETA; the live convergence plot; the live particle
// cloud on two parameters with the global best marked; the best gains and "Apply".

#include <array>
#include <map>
#include <string>
#include <vector>

#include <QWidget>

#include "io/session_io.hpp"
#include "workers/tuning_worker.hpp"

class QBoxLayout;
class QComboBox;
class QDoubleSpinBox;
class QGridLayout;
class QGroupBox;
class QLabel;
class QListWidget;
class QProgressBar;
class QPushButton;
class QSpinBox;
class QTableWidget;
class QwtPlot;
class QwtPlotCurve;
class QwtPlotMarker;

namespace wmr::ui {

class CloudWidget;
class ConvergenceWidget;

class PsoPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PsoPanel(const std::vector<std::string>& case_names, QWidget* parent = nullptr);

  /// The tuning request the boxes describe, and back.
  TuningRequest request() const;
  QComboBox* robustBox() const { return robust_; }
  QSpinBox* robustSamplesBox() const { return samples_; }
  void setRequest(const TuningRequest& request);
  /// The particle cloud's two axes (kParameters indices).
  std::array<std::size_t, 2> cloudAxes() const;
  void setCloudAxes(const std::array<std::size_t, 2>& axes);
  /// The controller being tuned: rows it does not read are disabled; the current case is not
  /// offered as a joint case.
  void setContext(const ControllerType& controller, const std::string& current_case);
  void setRunning(bool running);
  void showSnapshot(const TuningSnapshot& snapshot);
  void showFinished(const TuningRecord& record);
  void showFailure(const QString& message);

  QPushButton* startButton() const { return start_; }
  QPushButton* stopButton() const { return stop_; }
  QPushButton* applyButton() const { return apply_; }
  QProgressBar* progressBar() const { return progress_; }
  QLabel* statusLabel() const { return status_; }
  /// The line under the progress bar (what the last iteration or the run's end said).
  QString statusText() const;
  QLabel* bestLabel() const { return best_; }
  ConvergenceWidget* convergence() const { return convergence_; }
  QwtPlot* cloudPlot() const;
  /// Points in the cloud as last drawn.
  std::size_t cloudPoints() const;
  QSpinBox* particlesBox() const { return particles_; }
  QSpinBox* iterationsBox() const { return iterations_; }
  QSpinBox* seedBox() const { return seed_; }
  QSpinBox* threadsBox() const { return threads_; }
  QComboBox* presetBox() const { return preset_; }
  QDoubleSpinBox* c1Box() const { return c1_; }
  QDoubleSpinBox* velocityClampBox() const { return clamp_; }
  QDoubleSpinBox* effortWeightBox() const { return effort_; }
  QComboBox* optimiserBox() const { return optimiser_; }
  /// The further cases to tune jointly with the current one (tick boxes).
  QListWidget* jointList() const { return joint_; }
  QComboBox* polishBox() const { return polish_; }
  QDoubleSpinBox* polishShareBox() const { return polish_share_; }
  /// The chosen optimiser's option boxes (its registry entry's options, in order); none for pso.
  const std::vector<QDoubleSpinBox*>& optionBoxes() const { return option_boxes_; }

 Q_SIGNALS:
  void startRequested();
  void stopRequested();
  void applyRequested();
  void settingsChanged();

 protected:
  void resizeEvent(QResizeEvent* event) override;

 private:
  static constexpr int kPlotWidth = 180;        ///< the convergence plot's and the cloud's least width
  static constexpr int kSideBySideWidth = 240;  ///< each one's width when they are side by side
  void redrawCloud();
  void showBest(const ControllerParams& best);
  /// Builds the option boxes of the chosen optimiser with these values (the rest at defaults) and
  /// enables the swarm's boxes only for pso.
  void showOptimiserOptions(const OptionValues& values);
  /// The option boxes' values that differ from the defaults (as request() hands them on).
  OptionValues shownOptions() const;
  void enableForOptimiser(bool running);

  QBoxLayout* plots_;        ///< the convergence plot and the cloud: side by side or stacked
  QComboBox* optimiser_;     ///< optimisers(): pso, cmaes, …
  QComboBox* polish_;        ///< polishMethods(): none, bobyqa, …
  QDoubleSpinBox* polish_share_;
  double polish_step_ = PolishOptions{}.initial_step;  ///< no box: kept as the request set it
  double given_share_ = PolishOptions{}.share;         ///< as the request set it (the box rounds to 3 decimals)
  std::string shown_optimiser_ = "pso";                ///< whose options the boxes show
  OptionValues shown_values_;                          ///< the values they were given
  std::map<std::string, OptionValues> edited_options_;  ///< per optimiser, kept while another is chosen
  QGroupBox* options_group_;  ///< the chosen optimiser's own options
  QGridLayout* options_form_;
  std::vector<QDoubleSpinBox*> option_boxes_;
  std::vector<QLabel*> option_labels_;
  bool running_ = false;
  QComboBox* preset_;
  QSpinBox *particles_, *iterations_, *seed_, *threads_, *stall_;
  QDoubleSpinBox *c1_, *c2_, *inertia_, *inertia_end_, *constriction_, *clamp_;
  QDoubleSpinBox* effort_;     ///< the objective's effort weight (any optimiser)
  double given_effort_ = 0.0;  ///< the request's effort weight, kept exactly until the box is edited
  QComboBox* objective_;
  QComboBox* robust_;       ///< nominal, mean, worst, cvar (docs/model.md §11)
  QDoubleSpinBox* level_;   ///< cvar's α
  QSpinBox* samples_;       ///< K
  QTableWidget* table_;
  std::array<QDoubleSpinBox*, ControllerParams::kCount> lower_{}, upper_{};
  QListWidget* joint_;
  QPushButton *start_, *stop_, *apply_;
  QProgressBar* progress_;
  QLabel* status_;
  QLabel* best_;
  ConvergenceWidget* convergence_;
  QComboBox *cloud_x_, *cloud_y_;
  CloudWidget* cloud_;
  TuningSnapshot last_;
  PsoOptions kept_;  ///< the request's options as last set: those the panel has no box for are kept
  std::string current_case_;
  /// By the controller being tuned (setController; until then the seven gains).
  ParameterMask used_ = [] {
    ParameterMask m{};
    for (std::size_t i = 0; i < Gains::kCount; ++i) m[i] = true;
    return m;
  }();
};

}  // namespace wmr::ui
