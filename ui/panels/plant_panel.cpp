#include "panels/plant_panel.hpp"

#include <algorithm>
#include <cmath>

#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSignalBlocker>
#include <QSpinBox>
#include <QVBoxLayout>

#include "common/demand.hpp"
#include "panels/number_box.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_io.hpp"
#include "panels/exact_value.hpp"
#include "scenario/parameter_paths.hpp"
#include "scenario/scenario.hpp"

namespace wmr::ui {

namespace {

/// The built-in realistic plant, every part filled (its own robot's missing keys are the nominal's).
PlantSettings realisticLevels() {
  Scenario s;
  s.name = "realistic";
  return applyScenarioSettings(s, {plantSetting("realistic")}).plant;
}

DisturbanceProfile& channel(PlantSettings& p, bool torque) {
  if (!p.disturbance) p.disturbance = DisturbanceParams{};
  return torque ? p.disturbance->torque_Nm : p.disturbance->force_N;
}
const DisturbanceProfile& channel(const PlantSettings& p, bool torque) {
  static const DisturbanceProfile none;
  if (!p.disturbance) return none;
  return torque ? p.disturbance->torque_Nm : p.disturbance->force_N;
}

}  // namespace

PlantPanel::PlantPanel(const Registry& registry, QWidget* parent)
    : QWidget(parent), modules_(registry.plantEffects()), realistic_levels_(realisticLevels()) {
  auto* layout = new QVBoxLayout(this);
  auto* intro = new QLabel("The simulated robot: each effect checked is on (docs/model.md §10). The controller "
                           "keeps the nominal model of the Scenario panel.", this);
  intro->setWordWrap(true);
  intro->setStyleSheet("color: grey");
  layout->addWidget(intro);
  auto* buttons = new QHBoxLayout();
  realistic_ = new QPushButton("Realistic", this);
  realistic_->setToolTip("Every effect on, at the levels of docs/real-robot.md for this robot (share/plants/realistic.json)");
  ideal_ = new QPushButton("Ideal", this);
  ideal_->setToolTip("Every effect off: the paper's robot");
  buttons->addWidget(realistic_);
  buttons->addWidget(ideal_);
  buttons->addStretch(1);
  layout->addLayout(buttons);

  const char* titles[kGroups] = {"Model error (the plant's own robot)", "Wheel friction", "Disturbance Sᵀτ_d",
                                 "Drive limits", "Sensing"};
  const char* tips[kGroups] = {
      "The plant's mass, inertia and geometry; the controller's computed torque keeps the nominal ones",
      "Per wheel: τ_f = b φ̇ + c tanh(φ̇/ε), F(q̇) of eq. (1)",
      "Per channel, the sum of a constant, a step, a sine and band-limited noise (0 leaves a part out); "
      "positive values push backwards / turn clockwise, as eq. (14) writes τ_d",
      "A torque-controlled gear motor per wheel: |τ| ≤ τ_max and, with a no-load speed, the voltage limit's line "
      "τ ≤ τ_max (1 − φ̇/φ̇₀); the PID's integral stops while the torque is clamped",
      "What the controller reads: Gaussian noise on the pose and velocities, wheel speeds from quantised encoders "
      "(0: exact), and a delay before the torque acts; the scores use the true state"};
  const auto addGroup = [&](const QString& title, const QString& tip) {
    auto* g = new QGroupBox(title, this);
    g->setCheckable(true);
    g->setChecked(false);
    g->setToolTip(tip);
    g->setLayout(new QFormLayout());
    layout->addWidget(g);
    connect(g, &QGroupBox::toggled, this, [this] { Q_EMIT edited(); });
    groups_.push_back(g);
  };
  for (int g = 0; g < kGroups; ++g) addGroup(titles[g], tips[g]);
  for (const auto& type : modules_) {
    addGroup(QString::fromStdString(type->title), QString::fromStdString(type->description));
    groups_.back()->setObjectName(QString::fromStdString("plant-effect-" + type->name));
  }

  using P = PlantSettings;
  const auto robot = [](double RobotParams::*field) {
    return std::make_pair([field](const P& p) { return p.robot ? (*p.robot).*field : 0.0; },
                          [field](P& p, double v) {
                            if (!p.robot) p.robot = RobotParams{};
                            (*p.robot).*field = v;
                          });
  };
  const auto addRobot = [&](const char* key, const char* label, const char* unit, int decimals,
                            double RobotParams::*field) {
    const auto [get, set] = robot(field);
    addField(kModelError, QString("robot.") + key, label, unit, decimals, get, set, "plant.robot." + QString(key));
  };
  addRobot("mass_kg", "Mass m", " kg", 4, &RobotParams::mass_kg);
  addRobot("inertia_c_kgm2", "Inertia I_c", " kg·m²", 8, &RobotParams::inertia_c_kgm2);
  addRobot("half_track_m", "Half track L", " m", 4, &RobotParams::half_track_m);
  addRobot("wheel_radius_m", "Wheel radius r", " m", 4, &RobotParams::wheel_radius_m);
  addRobot("com_offset_m", "Offset d", " m", 4, &RobotParams::com_offset_m);

  const auto friction = [](double FrictionParams::*field) {
    return std::make_pair([field](const P& p) { return p.friction ? (*p.friction).*field : 0.0; },
                          [field](P& p, double v) {
                            if (!p.friction) p.friction = FrictionParams{};
                            (*p.friction).*field = v;
                          });
  };
  {
    auto [g1, s1] = friction(&FrictionParams::viscous_Nms);
    addField(kFriction, "friction.viscous_Nms", "Viscous b", " N·m·s/rad", 6, g1, s1, "plant.friction.viscous_Nms");
    auto [g2, s2] = friction(&FrictionParams::coulomb_Nm);
    addField(kFriction, "friction.coulomb_Nm", "Coulomb c", " N·m", 5, g2, s2, "plant.friction.coulomb_Nm");
    auto [g3, s3] = friction(&FrictionParams::smoothing_radps);
    addField(kFriction, "friction.smoothing_radps", "Width ε", " rad/s", 7, g3, s3,
             "plant.friction.smoothing_radps: the tanh's width; 1e-5 by default (docs/model.md §10)");
  }

  for (const bool torque : {false, true}) {
    const QString name = torque ? "torque_Nm" : "force_N";
    const QString unit = torque ? " N·m" : " N";
    const QString what = torque ? "Torque" : "Force";
    const QString base = "disturbance." + name;
    addField(kDisturbance, base + ".constant", what + " constant", unit, 4,
             [torque](const P& p) { return channel(p, torque).constant; },
             [torque](P& p, double v) { channel(p, torque).constant = v; }, "plant." + base + ".constant");
    // A part of the channel (step, sine, noise): present while its first number is not 0, made
    // from `fresh` when it becomes so; the second number is the part's (shown as `fresh`'s when absent).
    struct Number {
      const char* key;
      const char* label;
      QString unit;
      int decimals;
    };
    const auto addPart = [&]<class Part>(const char* part_key, std::optional<Part> DisturbanceProfile::*part, Part fresh,
                                         double Part::*first, const Number& a, double Part::*second, const Number& b) {
      const QString key = base + "." + part_key + ".";
      const auto value = [torque, part, fresh](double Part::*field) {
        return [torque, part, fresh, field](const P& p) {
          const std::optional<Part>& present = channel(p, torque).*part;
          return (present ? *present : fresh).*field;
        };
      };
      addField(kDisturbance, key + a.key, what + a.label, a.unit, a.decimals, value(first),
               [torque, part, fresh, first](P& p, double v) {
                 std::optional<Part>& present = channel(p, torque).*part;
                 if (v == 0.0) return present.reset();
                 if (!present) present = fresh;
                 (*present).*first = v;
               },
               "plant." + key + a.key + " (0: no " + part_key + ")", true);
      addField(kDisturbance, key + b.key, what + b.label, b.unit, b.decimals, value(second),
               [torque, part, second](P& p, double v) {
                 if (std::optional<Part>& present = channel(p, torque).*part) (*present).*second = v;
               },
               "plant." + key + b.key);
    };
    using Profile = DisturbanceProfile;
    addPart("step", &Profile::step, Profile::Step{}, &Profile::Step::value, {"value", " step", unit, 4},
            &Profile::Step::at_s, {"at_s", " step at", " s", 2});
    addPart("sine", &Profile::sine, Profile::Sine{0.0, 0.5, 0.0}, &Profile::Sine::amplitude,
            {"amplitude", " sine", unit, 4}, &Profile::Sine::frequency_hz, {"frequency_hz", " sine at", " Hz", 3});
    addPart("noise", &Profile::noise, Profile::Noise{}, &Profile::Noise::std, {"std", " noise σ", unit, 5},
            &Profile::Noise::bandwidth_hz, {"bandwidth_hz", " noise below", " Hz", 3});
  }

  addField(kActuator, "actuator.max_torque_Nm", "Max torque τ_max", " N·m", 4,
           [](const P& p) { return p.actuator ? p.actuator->max_torque_Nm : 0.0; },
           [](P& p, double v) {
             if (!p.actuator) p.actuator = ActuatorLimits{};
             p.actuator->max_torque_Nm = v;
           },
           "plant.actuator.max_torque_Nm: the stall torque at the wheel");
  addField(kActuator, "actuator.no_load_speed_radps", "No-load speed φ̇₀", " rad/s", 2,
           [](const P& p) { return p.actuator && p.actuator->no_load_speed_radps ? *p.actuator->no_load_speed_radps : 0.0; },
           [](P& p, double v) {
             if (!p.actuator) p.actuator = ActuatorLimits{};
             p.actuator->no_load_speed_radps = v > 0.0 ? std::optional<double>(v) : std::nullopt;
           },
           "plant.actuator.no_load_speed_radps at the wheel (0: no speed limit)", true);

  const auto sensing = [](double SensingParams::*field) {
    return std::make_pair([field](const P& p) { return p.sensing ? (*p.sensing).*field : 0.0; },
                          [field](P& p, double v) {
                            if (!p.sensing) p.sensing = SensingParams{};
                            (*p.sensing).*field = v;
                          });
  };
  const std::tuple<const char*, const char*, const char*, int, double SensingParams::*> noises[] = {
      {"x_m", "Noise σ x", " m", 4, &SensingParams::noise_x_m},
      {"y_m", "Noise σ y", " m", 4, &SensingParams::noise_y_m},
      {"theta_rad", "Noise σ θ", " rad", 4, &SensingParams::noise_theta_rad},
      {"v_mps", "Noise σ v", " m/s", 4, &SensingParams::noise_v_mps},
      {"omega_radps", "Noise σ ω", " rad/s", 4, &SensingParams::noise_omega_radps}};
  for (const auto& [key, label, unit, decimals, field] : noises) {
    auto [g, s] = sensing(field);
    addField(kSensing, QString("sensing.noise.") + key, label, unit, decimals, g, s, QString("plant.sensing.noise.") + key);
  }
  addField(kSensing, "sensing.encoder_counts_per_rev", "Encoder counts", " /rev", 0,
           [](const P& p) { return p.sensing && p.sensing->encoder_counts_per_rev ? *p.sensing->encoder_counts_per_rev : 0.0; },
           [](P& p, double v) {
             if (!p.sensing) p.sensing = SensingParams{};
             p.sensing->encoder_counts_per_rev = v > 0.0 ? std::optional<double>(v) : std::nullopt;
           },
           "plant.sensing.encoder_counts_per_rev per wheel revolution (0: the exact velocities)", true);
  {
    auto [g, s] = sensing(&SensingParams::delay_s);
    addField(kSensing, "sensing.delay_s", "Delay", " s", 4, g, s, "plant.sensing.delay_s: 0 … T0");
  }

  // The module effects: a box per field of each one's table.
  for (std::size_t m = 0; m < modules_.size(); ++m) {
    const std::shared_ptr<const PlantEffectType> type = modules_[m];
    for (std::size_t i = 0; i < type->fields.size(); ++i) {
      const NumberField& f = type->fields[i];
      const std::string name = type->name;
      const double fallback = f.default_value;
      addField(kGroups + m, QString::fromStdString(name + "." + f.key), QString::fromStdString(f.label),
               f.unit.empty() || f.unit == "-" ? QString() : QString::fromStdString(" " + f.unit), 6,
               [name, i, fallback](const P& p) {
                 const EffectSpec* e = p.effect(name);
                 return e ? e->values[i] : fallback;
               },
               [type, name, i](P& p, double v) {
                 if (!p.effect(name)) p.effects.push_back(EffectSpec::defaults(type));
                 p.effect(name)->values[i] = v;
               },
               QString::fromStdString("plant." + name + "." + f.key));
    }
  }

  auto* seed_row = new QFormLayout();
  seed_ = new NumberBox(this);
  seed_->setShownDecimals(0);
  seed_->setObjectName("plant.seed");
  seed_->setToolTip("plant.seed: the seed of the disturbance's and the sensors' noise (the same seed, the same run)");
  seed_row->addRow("Noise seed", seed_);
  layout->addLayout(seed_row);
  // By its key; on the ideal plant, which has no seed of its own, the plant as a whole.
  connect(seed_, qOverload<double>(&QDoubleSpinBox::valueChanged), this,
          [this](double value) { Q_EMIT numberEdited("plant.seed", value); });
  setRanges(registry);
  error_ = new QLabel(this);
  error_->setObjectName("plant-error");
  error_->setWordWrap(true);
  error_->setStyleSheet("color: #b00000; font-weight: bold");
  error_->hide();
  layout->addWidget(error_);
  layout->addStretch(1);

  connect(realistic_, &QPushButton::clicked, this, [this] {
    // The built-in effects on at their levels, and each module effect that has a realistic level;
    // the others as they are.
    PlantSettings levels = realistic_levels_;
    levels.seed = static_cast<std::uint64_t>(seed_->value());  // the case's noise stays the case's
    std::vector<bool> on(groups_.size(), true);
    for (std::size_t m = 0; m < modules_.size(); ++m) {
      const std::shared_ptr<const PlantEffectType>& type = modules_[m];
      if (type->realistic.empty()) {
        levels.effects.push_back(shownEffect(type));
        on[kGroups + m] = groups_[kGroups + m]->isChecked();
      } else {
        levels.effects.push_back(EffectSpec{type, type->realistic});
      }
    }
    show(levels, on);
    Q_EMIT edited("Realistic plant");
  });
  connect(ideal_, &QPushButton::clicked, this, [this] {
    for (QGroupBox* g : groups_) {
      const QSignalBlocker block(g);
      g->setChecked(false);
    }
    Q_EMIT edited("Ideal plant");
  });
}

void PlantPanel::addField(std::size_t g, const QString& key, const QString& label, const QString& unit, int decimals,
                          std::function<double(const PlantSettings&)> get, std::function<void(PlantSettings&, double)> set,
                          const QString& tip, bool none_at_zero) {
  auto* box = new NumberBox(groups_[g]);
  setShownDecimals(box, decimals);
  box->setSuffix(unit);
  box->setKeyboardTracking(false);
  box->setToolTip(tip);
  box->setObjectName("plant." + key);
  static_cast<QFormLayout*>(groups_[g]->layout())->addRow(label, box);
  connect(box, qOverload<double>(&QDoubleSpinBox::valueChanged), this, [this, key, g, none_at_zero](double value) {
    if (none_at_zero || !groups_[g]->isChecked()) return Q_EMIT edited();
    Q_EMIT numberEdited("plant." + key, value);
  });
  fields_.push_back({key, g, box, std::move(get), std::move(set), none_at_zero});
}

void PlantPanel::setRanges(const Registry& registry) {
  // A plant with every part and every optional number, so that the table has each box's key.
  Scenario every;
  every.trajectory = TrajectorySpec::defaults(registry.trajectories().front());
  every.plant = realistic_levels_;
  PlantSettings& p = every.plant;
  if (!p.robot) p.robot = RobotParams{};
  if (!p.friction) p.friction = FrictionParams{};
  if (!p.disturbance) p.disturbance = DisturbanceParams{};
  for (DisturbanceProfile* c : {&p.disturbance->force_N, &p.disturbance->torque_Nm}) {
    if (!c->step) c->step = DisturbanceProfile::Step{};
    if (!c->sine) c->sine = DisturbanceProfile::Sine{};
    if (!c->noise) c->noise = DisturbanceProfile::Noise{};
  }
  if (!p.actuator) p.actuator = ActuatorLimits{};
  if (!p.actuator->no_load_speed_radps) p.actuator->no_load_speed_radps = 1.0;
  if (!p.sensing) p.sensing = SensingParams{};
  if (!p.sensing->encoder_counts_per_rev) p.sensing->encoder_counts_per_rev = 1.0;
  for (const auto& type : modules_) p.effects.push_back(EffectSpec::defaults(type));
  const std::vector<ScenarioParameter> table = scenarioParameters(every);
  setParameterRange(seed_, findParameter(table, "plant.seed")->info, seed_->toolTip());
  for (const Field& f : fields_) {
    const ScenarioParameter* parameter = findParameter(table, "plant." + f.key.toStdString());
    WMR_DEMAND(parameter && "a Plant box without a number in the parameter table");
    ParameterInfo info = parameter->info;
    if (f.none_at_zero && info.range.lower >= 0.0) info.range.lower = 0.0, info.range.lower_open = false;  // 0: none
    setParameterRange(static_cast<NumberBox*>(f.box), info, f.box->toolTip());
  }
}

void PlantPanel::showError(const QString& message) {
  error_->setText(message);
  error_->setVisible(!message.isEmpty());
}

QGroupBox* PlantPanel::effectGroup(const std::string& name) const {
  for (std::size_t m = 0; m < modules_.size(); ++m)
    if (modules_[m]->name == name) return groups_[kGroups + m];
  return nullptr;
}

EffectSpec PlantPanel::shownEffect(const std::shared_ptr<const PlantEffectType>& type) const {
  PlantSettings values = shown_;
  for (const Field& f : fields_) f.set(values, exactOr(f.box, f.get(shown_)));
  const EffectSpec* e = values.effect(type->name);
  return e ? *e : EffectSpec::defaults(type);
}

QDoubleSpinBox* PlantPanel::box(const QString& key) const {
  for (const Field& f : fields_)
    if (f.key == key) return f.box;
  return nullptr;
}

void PlantPanel::show(const PlantSettings& values, const std::vector<bool>& on) {
  shown_ = values;
  for (const Field& f : fields_) {
    const QSignalBlocker block(f.box);
    f.box->setValue(f.get(shown_));
  }
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const QSignalBlocker block(groups_[g]);
    groups_[g]->setChecked(on[g]);
  }
  const QSignalBlocker block(seed_);
  seed_->setValue(static_cast<double>(values.seed));
}

void PlantPanel::setPlant(const PlantSettings& plant, const RobotParams& nominal) {
  // The groups that are off show what they would start with: the nominal robot, the realistic levels.
  PlantSettings values = plant;
  if (!values.robot) values.robot = nominal;
  if (!values.friction) values.friction = realistic_levels_.friction;
  if (!values.disturbance) values.disturbance = realistic_levels_.disturbance;
  if (!values.actuator) values.actuator = realistic_levels_.actuator;
  if (!values.sensing) values.sensing = realistic_levels_.sensing;
  std::vector<bool> on{plant.robot.has_value(), plant.friction.has_value(), plant.disturbance.has_value(),
                       plant.actuator.has_value(), plant.sensing.has_value()};
  // A module effect that is off shows its defaults.
  for (const auto& type : modules_) {
    on.push_back(plant.effect(type->name) != nullptr);
    if (!values.effect(type->name)) values.effects.push_back(EffectSpec::defaults(type));
  }
  show(values, on);
}

void PlantPanel::setNominal(const RobotParams& nominal) {
  if (groups_[kModelError]->isChecked()) return;
  shown_.robot = nominal;
  for (const Field& f : fields_)
    if (f.group == kModelError) {
      const QSignalBlocker block(f.box);
      f.box->setValue(f.get(shown_));
    }
}

PlantSettings PlantPanel::plant() const {
  PlantSettings values = shown_;
  for (const Field& f : fields_) f.set(values, exactOr(f.box, f.get(shown_)));
  PlantSettings p;
  if (groups_[kModelError]->isChecked()) p.robot = values.robot;
  if (groups_[kFriction]->isChecked()) p.friction = values.friction;
  if (groups_[kDisturbance]->isChecked()) p.disturbance = values.disturbance ? values.disturbance : DisturbanceParams{};
  if (groups_[kActuator]->isChecked()) p.actuator = values.actuator;
  if (groups_[kSensing]->isChecked()) p.sensing = values.sensing;
  for (std::size_t m = 0; m < modules_.size(); ++m)
    if (groups_[kGroups + m]->isChecked()) p.effects.push_back(*values.effect(modules_[m]->name));
  p.seed = static_cast<std::uint64_t>(seed_->value());
  return p;
}

}  // namespace wmr::ui
