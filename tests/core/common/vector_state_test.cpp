// The cause of the window's slow second PSO run (tests/benchmarks/README.md, issue 15 item 0): a
// thread inherits its creator's dirty upper vector state, and the simulator must clear it.

#include <gtest/gtest.h>

#include <optional>
#include <thread>

#include "common/vector_state.hpp"
#include "support/paper_cases.hpp"
#include "support/vector_state_probe.hpp"
#include "tuning/tuning_run.hpp"

namespace wmr {
namespace {

using testing::dirtyUpperVectorState;
using testing::upperVectorStateInUse;

bool probeWorks() { return upperVectorStateInUse().has_value() && dirtyUpperVectorState(); }

TEST(VectorState, ClearingEmptiesTheUpperHalves) {
  if (!probeWorks()) GTEST_SKIP() << "this CPU cannot report its AVX state";
  ASSERT_TRUE(dirtyUpperVectorState());
  ASSERT_EQ(upperVectorStateInUse(), std::optional<bool>(true));  // the probe sees what it did
  clearUpperVectorState();
  EXPECT_EQ(upperVectorStateInUse(), std::optional<bool>(false));
}

TEST(VectorState, AThreadBornDirtySimulatesClean) {
  if (!probeWorks()) GTEST_SKIP() << "this CPU cannot report its AVX state";
  const Scenario s = testing::loadPaperCase("circle-1");
  std::optional<bool> inherited, after_run;
  ASSERT_TRUE(dirtyUpperVectorState());  // as the GUI thread after drawing
  std::thread t([&] {
    inherited = upperVectorStateInUse();
    testing::simulate(s);
    after_run = upperVectorStateInUse();
  });
  t.join();
  clearUpperVectorState();
  EXPECT_EQ(inherited, std::optional<bool>(true)) << "the new thread did not inherit the state: the test shows nothing";
  EXPECT_EQ(after_run, std::optional<bool>(false)) << "the simulator left the inherited state dirty";
}

}  // namespace
}  // namespace wmr
