#pragma once
// A reference trajectory type as the registry (scenario/registry.hpp) knows it, described once:
// its name in files, its description, the fields of its parameters (key, label, unit, default and
// the rule a valid value obeys) and its factory. The field table drives the scenario file's
// reading and writing, validation ("trajectory.<key>: …") and the window's reference form.
// Each shape's source file defines its entry; a new shape is that file plus one registration line.

#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "common/value_check.hpp"
#include "trajectory/trajectory.hpp"

namespace wmr {

struct TrajectoryField {
  std::string key;    ///< "radius_m": the key in scenario files, with its unit
  std::string label;  ///< "radius", as the window shows it
  std::string unit;   ///< "m"
  double default_value = 0.0;
  ValueRule rule = ValueRule::Finite;
};

struct TrajectoryType {
  std::string name;         ///< "circle": the scenario file's trajectory.type
  std::string description;  ///< one line, naming the paper's section and equations
  std::vector<TrajectoryField> fields;
  /// Builds the reference from values in `fields` order, already checked by their rules.
  std::function<std::unique_ptr<Trajectory>(std::span<const double>)> make;

  std::optional<std::size_t> fieldIndex(std::string_view key) const;
};

/// A trajectory as a scenario holds it: its type and the values of the type's fields.
struct TrajectorySpec {
  std::shared_ptr<const TrajectoryType> type;
  std::vector<double> values;  ///< in type->fields order

  /// The type's defaults.
  static TrajectorySpec defaults(std::shared_ptr<const TrajectoryType> type);
  double get(std::string_view key) const;  ///< WMR_DEMAND that the key exists
  void set(std::string_view key, double value);
  const std::string& typeName() const { return type->name; }
  /// Each value by its field's rule; throws std::invalid_argument naming "trajectory.<key>".
  void validate() const;
  std::unique_ptr<Trajectory> make() const;  ///< validates first
  bool operator==(const TrajectorySpec& other) const { return type->name == other.type->name && values == other.values; }
};

}  // namespace wmr
