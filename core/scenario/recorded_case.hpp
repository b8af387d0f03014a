#pragma once
// A logged run's samples as the reference of a case (the window's "Open recorded path"): the case
// with a `recorded` trajectory of the samples (its smoothing kept if it was one already), the run
// as long as the recording, the robot at rest where the reference starts and facing along it,
// named after the file and with no paper MSE (the paper's numbers are another path's).

#include <string>
#include <vector>

#include "scenario/registry.hpp"
#include "scenario/scenario.hpp"

namespace wmr {

struct RecordedCase {
  Scenario scenario;
  /// The uncertainty keys left out: a number a recorded path does not have (a circle's radius),
  /// or a start drawn around absolute values (a uniform's bounds, a normal's own mean) that were
  /// the old start's. The uncertainty keeps the rest (none left: no uncertainty).
  std::vector<std::string> dropped;
};

/// `from` with the samples of the file `file_name` (its name, for the case's name and
/// description) as its reference. Throws std::invalid_argument for samples no spline follows or a
/// case that is then not valid (naming the field).
RecordedCase recordedCase(const Scenario& from, std::vector<PathPoint> samples, const std::string& file_name,
                          const Registry& registry);

}  // namespace wmr
