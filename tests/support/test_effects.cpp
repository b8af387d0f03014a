#include "support/test_effects.hpp"

#include <memory>
#include <span>

namespace wmr::testing {

namespace {

using namespace state_index;

/// f_e = (−c_v v, −c_ω ω).
class Drag final : public PlantForce {
 public:
  Drag(double linear, double angular) : linear_(linear), angular_(angular) {}
  EffectTerm at(double, const PlantState& s, const Eigen::Vector2d&) const override {
    EffectTerm e;
    e.body = {-linear_ * s[kV], -angular_ * s[kOmega]};
    return e;
  }

 private:
  double linear_, angular_;
};

/// τ_e = −b φ̇ per wheel: the built-in friction with no Coulomb part, as a module.
class WheelViscous final : public PlantForce {
 public:
  explicit WheelViscous(double b) : b_(b) {}
  EffectTerm at(double, const PlantState&, const Eigen::Vector2d& w) const override {
    EffectTerm e;
    e.wheel_torque_Nm = -b_ * w;
    return e;
  }

 private:
  double b_;
};

}  // namespace

PlantEffectType dragEffectType() {
  PlantEffectType type{"test_drag",
                       "test drag",
                       "f = −c_v v, −c_ω ω",
                       {{"linear_Nspm", "linear", "N·s/m", 0.0, ValueRule::NonNegative},
                        {"angular_Nmsprad", "angular", "N·m·s/rad", 0.0, ValueRule::NonNegative}},
                       [](std::span<const double> v, const RobotParams&) { return std::make_unique<Drag>(v[0], v[1]); },
                       {},
                       {}};
  // The speeds at which the drag takes 0.01 N and 1 mN·m: a level on v (the velocity figure's left
  // axis) and one on ω (its right axis), for the figures' test.
  type.lines = [](std::span<const double> v, const RobotParams&) {
    std::vector<EffectLine> lines;
    if (v[0] > 0.0) lines.push_back({EffectLine::Signal::Speed, "test drag 0.01 N", 0.01 / v[0], false});
    if (v[1] > 0.0) lines.push_back({EffectLine::Signal::YawRate, "test drag 1 mN·m", 1e-3 / v[1], true});
    return lines;
  };
  type.realistic = {0.05, 0.002};
  return type;
}

PlantEffectType viscousEffectType() {
  return {"test_viscous",
          "test viscous",
          "τ_e = −b φ̇",
          {{"viscous_Nms", "b", "N·m·s/rad", 0.0, ValueRule::NonNegative}},
          [](std::span<const double> v, const RobotParams&) { return std::make_unique<WheelViscous>(v[0]); },
          {},
          {}};
}

const Registry& registryWithTestEffects() {
  static const Registry r = [] {
    Registry x = Registry::builtin();
    x.add(dragEffectType());
    x.add(viscousEffectType());
    return x;
  }();
  return r;
}

}  // namespace wmr::testing
