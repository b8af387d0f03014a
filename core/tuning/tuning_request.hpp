#pragma once
// One tuning request: which optimiser with which options and seed, what to tune against what
// objective, and which cases together. The command line, the window's PSO panel, the session file
// and the report all hold this one type (its JSON form: io/tuning_request_io.hpp).

#include <cstdint>
#include <string>
#include <vector>

#include "optim/option_spec.hpp"
#include "optim/polish.hpp"
#include "optim/pso.hpp"
#include "tuning/tuning_problem.hpp"

namespace wmr {

struct TuningRequest {
  std::string optimiser = "pso";  ///< a name of optimisers() (tuning/optimisers.hpp)
  PsoPreset preset = PsoPreset::Paper;
  PsoOptions pso = PsoOptions::preset(PsoPreset::Paper);  ///< the preset's unless edited; pso.threads serves every optimiser
  /// Another optimiser's options (its registry entry's `options`), those not given at their defaults.
  OptionValues optimiser_options;
  PolishOptions polish;  ///< a local polish after the optimiser, on a share of the same budget
  std::uint64_t seed = 1;         ///< the same seed gives the same result at any thread count
  TuningOptions tuning;           ///< parameters, bounds, objective, effort weight
  bool joint = false;             ///< command line: all given scenarios tuned as one problem
  std::vector<std::string> joint_with;  ///< window: built-in cases tuned together with the current one

  /// The preset and its coefficients (c1, c2, w first and last, χ); size, threads and the stall
  /// stop are kept.
  void usePreset(PsoPreset p);
  bool operator==(const TuningRequest&) const = default;
};

}  // namespace wmr
