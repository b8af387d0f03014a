#pragma once
// Every number of a scenario, addressed by its key path and typed (docs/model.md §14): one table
// maps "robot.mass_kg", "plant.friction.coulomb_Nm", "trajectory.radius_m", "controller.gains.k1",
// … to an accessor on the Scenario struct, with the number's label, unit and range. The key path
// is the scenario file's (io/scenario_io.hpp), so a key means the same in a file, in --set, in an
// uncertainty and here; but nothing here goes through JSON. Uncertainty sampling and its key
// checks, --set of numbers and the case document's edit of a number by key address numbers
// through this table, and constraints, margins and estimation are to; JSON stays at the file
// boundaries. The window's Scenario and Plant boxes are the table's numbers: they take its ranges
// and send their values by key (but for the Plant boxes whose 0 means "none").
//
// A parameter is *present* in a scenario when the scenario has the part that holds it:
// plant.friction.* only with a friction, trajectory.radius_m only on a circle, controller.
// fractional.* only where the file writes them. plant.robot.KEY is always present: a plant
// without a robot of its own has the nominal one, and setting plant.robot.KEY gives it one, a copy
// of the nominal robot with KEY changed (as the file's plant.robot with that one key does).

#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/scenario.hpp"

namespace wmr {

/// The values a number may take on its own, [lower, upper] with either end open; the checks that
/// couple two numbers (a step within T0, a delay within T0) stay in Scenario::validate().
struct ValueRange {
  double lower = -std::numeric_limits<double>::infinity();
  double upper = std::numeric_limits<double>::infinity();
  bool lower_open = true, upper_open = true;
  bool whole = false;  ///< a whole number (a seed, a count)
  bool contains(double value) const;
  /// "a number > 0", "a whole number 1 … 1e+06", "a number in (0, 2)": for messages and tooltips.
  std::string text() const;
  static ValueRange of(ValueRule rule);
};

struct ParameterInfo {
  std::string key;    ///< "plant.robot.mass_kg": the scenario file's key path
  std::string label;  ///< "plant mass": as a person reads it
  std::string unit;   ///< "kg" ("-" for none)
  ValueRange range;
  /// May an uncertainty name it (a number under robot, plant, trajectory or initial, not a seed).
  bool sampled = false;
};

/// One number of a scenario: its description and accessors. get() is nullopt where the scenario
/// lacks the part that holds it; set() demands it present (WMR_DEMAND) and does not check the
/// value (Scenario::validate() does, naming the key).
struct ScenarioParameter {
  ParameterInfo info;
  std::function<std::optional<double>(const Scenario&)> get;
  std::function<void(Scenario&, double)> set;
};

/// Every parameter present in the scenario, in the order of its file (robot, plant, trajectory,
/// initial, simulation, controller, paper_mse, target_mse; each object's keys as written).
std::vector<ScenarioParameter> scenarioParameters(const Scenario& scenario);
/// The parameter at KEY if present in the scenario, else nullopt.
std::optional<ScenarioParameter> findParameter(const Scenario& scenario, std::string_view key);
/// The parameter at KEY in a table scenarioParameters() made, else nullptr: for many keys of one
/// scenario, which findParameter would make the table for again each time.
const ScenarioParameter* findParameter(const std::vector<ScenarioParameter>& table, std::string_view key);
/// The keys an uncertainty may name in the scenario (info.sampled), in scenarioParameters' order.
std::vector<std::string> sampledKeys(const Scenario& scenario);

}  // namespace wmr
