#pragma once
// The Plant panel (docs/model.md §10): how the simulated robot differs from the paper's ideal one.
// Each effect is a checkable group (checked: on): the plant's own robot parameters (model error),
// wheel friction, the disturbance per channel, the drives' torque limits and the sensing (noise,
// encoders, delay), with the seed of every random stream. Unchecked groups keep their numbers for
// when they are switched on again; a group switched on for the first time starts at docs/real-robot.md's
// realistic levels. "Realistic" switches everything on at those levels, "Ideal" everything off.

#include <functional>
#include <tuple>
#include <vector>

#include <QWidget>

#include "model/plant_settings.hpp"

class QDoubleSpinBox;
class QGroupBox;
class QLabel;
class QPushButton;
class QSpinBox;

namespace wmr::ui {

class PlantPanel : public QWidget {
  Q_OBJECT

 public:
  explicit PlantPanel(QWidget* parent = nullptr);

  /// Shows a scenario's plant (no edited()); `nominal` fills the model-error group when it is off.
  void setPlant(const PlantSettings& plant, const RobotParams& nominal);
  /// The plant as the panel sets it (the checked groups only).
  PlantSettings plant() const;

  enum Group { kModelError, kFriction, kDisturbance, kActuator, kSensing, kGroups };
  QGroupBox* group(Group g) const { return groups_[g]; }
  QPushButton* realisticButton() const { return realistic_; }
  QPushButton* idealButton() const { return ideal_; }
  /// The box of a field by its scenario key below "plant", e.g. "friction.coulomb_Nm"; nullptr if none.
  QDoubleSpinBox* box(const QString& key) const;

 Q_SIGNALS:
  void edited();

 private:
  struct Field {
    QString key;
    QDoubleSpinBox* box;
    std::function<double(const PlantSettings&)> get;
    std::function<void(PlantSettings&, double)> set;
  };
  void addField(Group g, const QString& key, const QString& label, const QString& unit, double max, int decimals,
                std::function<double(const PlantSettings&)> get, std::function<void(PlantSettings&, double)> set,
                const QString& tip);
  void show(const PlantSettings& values, const std::vector<bool>& on);

  QGroupBox* groups_[kGroups] = {};
  std::vector<Field> fields_;
  QSpinBox* seed_ = nullptr;
  QPushButton* realistic_ = nullptr;
  QPushButton* ideal_ = nullptr;
  PlantSettings realistic_levels_;
  PlantSettings shown_;  ///< every part filled: the values the boxes show, exact
};

}  // namespace wmr::ui
