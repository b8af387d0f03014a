#include "control/controller.hpp"

#include <cstring>
#include <stdexcept>

#include <gtest/gtest.h>

#include "support/paper_cases.hpp"

namespace wmr {
namespace {

using testing::kPaperCaseNames;
using testing::loadPaperCase;
using testing::simulate;

bool bitIdentical(const RunLog& a, const RunLog& b) {
  return a.samples.size() == b.samples.size() &&
         std::memcmp(a.samples.data(), b.samples.data(), a.samples.size() * sizeof(Sample)) == 0;
}

TEST(ControllerTest, PaperPidWithUnitProportionalGainIsComputedTorqueToTheLastBit) {
  for (const std::string& name : kPaperCaseNames) {
    Scenario s = loadPaperCase(name);
    s.gains.Kp = 1.0;
    s.gains.Ki = 0.0;
    s.gains.Kd = 0.0;
    RunLog pid, ct;
    simulate(s, &pid, "paper-pid");
    simulate(s, &ct, "computed-torque");
    ASSERT_FALSE(pid.samples.empty());
    EXPECT_TRUE(bitIdentical(pid, ct)) << name;
  }
}

TEST(ControllerTest, PaperPidWithOtherGainsDiffersFromComputedTorque) {
  Scenario s = loadPaperCase("circle-1");
  s.gains.Kp = 1.2;
  RunLog pid, ct;
  simulate(s, &pid, "paper-pid");
  simulate(s, &ct, "computed-torque");
  EXPECT_FALSE(bitIdentical(pid, ct));
}

TEST(ControllerTest, VelocityPidWithKpEqualToK4IsComputedTorque) {
  // u2 = V̇_c + Kp (V_c − V) is u1 of eq. (23) when Kp = k4 and Ki = Kd = 0.
  Scenario s = loadPaperCase("infinity-1");
  s.gains.Kp = s.gains.k4;
  s.gains.Ki = s.gains.Kd = 0.0;
  RunLog vel, ct;
  simulate(s, &vel, "velocity-pid");
  simulate(s, &ct, "computed-torque");
  ASSERT_EQ(vel.samples.size(), ct.samples.size());
  for (std::size_t k = 0; k < vel.samples.size(); ++k) {
    EXPECT_NEAR(vel.samples[k].tau_r, ct.samples[k].tau_r, 1e-12);
    EXPECT_NEAR(vel.samples[k].x, ct.samples[k].x, 1e-12);
  }
}

TEST(ControllerTest, PidMemoryFollowsTheDiscreteRulesOfTheModelsSection7) {
  // Robot at rest on the reference point of a resting reference with heading error 0 but a
  // lateral offset: u1 is constant while the state is held, so the PID terms are predictable.
  const RobotDynamics model{RobotParams{}};
  Gains g;
  g.Kp = 0.0;
  g.Ki = 2.0;
  g.Kd = 0.0;
  const auto pid = makeController("paper-pid", g, model);
  const auto ct = makeController("computed-torque", g, model);
  ReferenceSample ref;
  ref.x = 0.5;  // e1 = 0.5 → u1 = (k4 k1 e1, 0) with V = 0 and a still reference
  PlantState s = PlantState::Zero();
  const auto memory_owner = pid->makeState(), unused_owner = ct->makeState();
  ControllerState &memory = *memory_owner, &unused = *unused_owner;
  const double T0 = 0.1;
  const Eigen::Vector2d u1 = ct->compute(ref, s, T0, unused).law.u1;
  // I_0 = T0 u1 → u2 = Ki T0 u1; the torque is the computed torque of that acceleration.
  const ControlCommand first = pid->compute(ref, s, T0, memory);
  EXPECT_LT((first.tau - model.computedTorque(s.segment<2>(state_index::kV), 2.0 * T0 * u1)).norm(), 1e-15);
  const ControlCommand second = pid->compute(ref, s, T0, memory);  // I_1 = 2 T0 u1
  EXPECT_LT((second.tau - model.computedTorque(s.segment<2>(state_index::kV), 2.0 * 2 * T0 * u1)).norm(), 1e-15);

  // Derivative: D_0 = 0, then (ē_1 − ē_0)/T0.
  g.Ki = 0.0;
  g.Kd = 1.0;
  const auto pd = makeController("paper-pid", g, model);
  const auto dm_owner = pd->makeState();
  ControllerState& dm = *dm_owner;
  EXPECT_LT(pd->compute(ref, s, T0, dm).tau.norm(), 1e-15);
  ReferenceSample moved = ref;
  moved.x = 0.6;  // ē changes by k4 k1 · 0.1
  const Eigen::Vector2d u1b = ct->compute(moved, s, T0, unused).law.u1;
  const ControlCommand d1 = pd->compute(moved, s, T0, dm);
  EXPECT_LT((d1.tau - model.computedTorque(s.segment<2>(state_index::kV), (u1b - u1) / T0)).norm(), 1e-13);
}

TEST(ControllerTest, OneDescriptionServesManyRunsBecauseMemoryIsPerRun) {
  Scenario s = loadPaperCase("circle-2");
  s.gains.Ki = 0.5;
  RunLog first, second;
  simulate(s, &first);
  simulate(s, &second);
  EXPECT_TRUE(bitIdentical(first, second));
}

TEST(ControllerTest, AStateAnotherControllerMadeIsAnInternalErrorNotUndefinedBehaviour) {
  const RobotDynamics model{RobotParams{}};
  const auto pid = builtinRegistry().controller("paper-pid")->make(ControllerParams{}, model);
  const auto fopid = builtinRegistry().controller("fopid")->make(ControllerParams{}, model);
  const ReferenceSample ref{};
  const PlantState measured = PlantState::Zero();
  const std::unique_ptr<ControllerState> pid_state = pid->makeState(), fopid_state = fopid->makeState();
  EXPECT_NO_THROW((void)pid->compute(ref, measured, 0.1, *pid_state));
  EXPECT_NO_THROW((void)fopid->compute(ref, measured, 0.1, *fopid_state));
  EXPECT_THROW((void)pid->compute(ref, measured, 0.1, *fopid_state), InternalError);
  EXPECT_THROW((void)fopid->compute(ref, measured, 0.1, *pid_state), InternalError);
}

TEST(ControllerTest, UnknownNameIsRejectedWithTheChoices) {
  const RobotDynamics model{RobotParams{}};
  EXPECT_EQ(testing::invalidArgumentMessage([&] { makeController("pid", Gains{}, model); }),
            "controller.name: expected one of paper-pid velocity-pid computed-torque kinematic fopid, got 'pid'");
  Gains bad;
  bad.k1 = -1;
  EXPECT_THROW(makeController("kinematic", bad, model), std::invalid_argument);
  for (const auto& type : builtinRegistry().controllers())
    EXPECT_EQ(type->make(ControllerParams{}, model)->name(), type->name);
}

}  // namespace
}  // namespace wmr
