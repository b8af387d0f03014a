#pragma once
// The Plant panel (docs/model.md §10): how the simulated robot differs from the paper's ideal one.
// Each effect is a checkable group (checked: on): the plant's own robot parameters (model error),
// wheel friction, the disturbance per channel, the drives' torque limits and the sensing (noise,
// encoders, delay), with the seed of every random stream. Unchecked groups keep their numbers for
// when they are switched on again; a group switched on for the first time starts at docs/real-robot.md's
// realistic levels. "Realistic" switches everything on at those levels, "Ideal" everything off.
// Every module effect of the registry (model/plant_effect.hpp) has a group too, with a box per field
// of its table, starting at the fields' defaults; Realistic switches one on at its realistic level
// where its type has one (PlantEffectType::realistic), and leaves the others as they are.

#include <functional>
#include <tuple>
#include <vector>

#include <QWidget>

#include "model/plant_settings.hpp"
#include "scenario/registry.hpp"

class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace wmr::ui {
class NumberBox;
}

namespace wmr::ui {

class PlantPanel : public QWidget {
  Q_OBJECT

 public:
  /// registry: the module effects it has a group for (the window's registry).
  explicit PlantPanel(const Registry& registry, QWidget* parent = nullptr);

  /// Shows a scenario's plant (no edited()); `nominal` fills the model-error group when it is off.
  void setPlant(const PlantSettings& plant, const RobotParams& nominal);
  /// The nominal robot edited (the Scenario dock): the model-error group, while it is off, shows
  /// it, so that switching it on starts from the robot as it now is.
  void setNominal(const RobotParams& nominal);
  /// The plant as the panel sets it (the checked groups only).
  PlantSettings plant() const;

  enum Group { kModelError, kFriction, kDisturbance, kActuator, kSensing, kGroups };
  QGroupBox* group(Group g) const { return groups_[g]; }
  /// A module effect's group, by its name ("rolling_drag"); nullptr if the registry has none.
  QGroupBox* effectGroup(const std::string& name) const;
  QPushButton* realisticButton() const { return realistic_; }
  QPushButton* idealButton() const { return ideal_; }
  /// A problem of the plant (a delay longer than T0), under the groups; empty: none.
  void showError(const QString& message);
  QLabel* errorLabel() const { return error_; }
  /// The box of a field by its scenario key below "plant", e.g. "friction.coulomb_Nm"; nullptr if none.
  QDoubleSpinBox* box(const QString& key) const;

 Q_SIGNALS:
  /// The plant as a whole (plant()): a group switched on or off, the seed, a number whose 0 means
  /// "none" (a disturbance part, the no-load speed, the encoder), a box of a group that is off.
  /// action: "Realistic plant" or "Ideal plant" for the buttons (an undo step of its own), else empty.
  void edited(QString action = {});
  /// A box of a group that is on, by its number's key path ("plant.friction.coulomb_Nm"), as typed.
  /// The case may lack the number (a step's time while the step is 0): then the plant as a whole.
  void numberEdited(QString key, double value);

 private:
  struct Field {
    QString key;  ///< below "plant"
    std::size_t group;
    QDoubleSpinBox* box;
    std::function<double(const PlantSettings&)> get;
    std::function<void(PlantSettings&, double)> set;
    bool none_at_zero;  ///< 0 means the part is absent: not the parameter table's number
  };
  /// A box of group g; its range is the parameter table's for "plant." + key (with 0 for none_at_zero).
  void addField(std::size_t g, const QString& key, const QString& label, const QString& unit, int decimals,
                std::function<double(const PlantSettings&)> get, std::function<void(PlantSettings&, double)> set,
                const QString& tip, bool none_at_zero = false);
  /// Every box's range from the parameter table, found on a plant with every part.
  void setRanges(const Registry& registry);
  void show(const PlantSettings& values, const std::vector<bool>& on);
  /// A module effect as its boxes show it (on or off).
  EffectSpec shownEffect(const std::shared_ptr<const PlantEffectType>& type) const;

  std::vector<QGroupBox*> groups_;  ///< the built-in effects' (Group order), then the modules'
  std::vector<std::shared_ptr<const PlantEffectType>> modules_;
  std::vector<Field> fields_;
  NumberBox* seed_ = nullptr;  ///< plant.seed: a whole number up to 2^53, as the file takes
  QLabel* error_ = nullptr;
  QPushButton* realistic_ = nullptr;
  QPushButton* ideal_ = nullptr;
  PlantSettings realistic_levels_;
  PlantSettings shown_;  ///< every part filled: the values the boxes show, exact
};

}  // namespace wmr::ui
