#include "trajectory/trajectory_type.hpp"

#include "common/demand.hpp"

namespace wmr {

std::optional<std::size_t> TrajectoryType::fieldIndex(std::string_view key) const {
  for (std::size_t i = 0; i < fields.size(); ++i)
    if (fields[i].key == key) return i;
  return std::nullopt;
}

TrajectorySpec TrajectorySpec::defaults(std::shared_ptr<const TrajectoryType> type) {
  WMR_DEMAND(type != nullptr);
  TrajectorySpec spec{std::move(type), {}};
  for (const TrajectoryField& f : spec.type->fields) spec.values.push_back(f.default_value);
  return spec;
}

double TrajectorySpec::get(std::string_view key) const {
  const auto i = type->fieldIndex(key);
  WMR_DEMAND(i.has_value());
  return values[*i];
}

void TrajectorySpec::set(std::string_view key, double value) {
  const auto i = type->fieldIndex(key);
  WMR_DEMAND(i.has_value());
  values[*i] = value;
}

void TrajectorySpec::validate() const {
  WMR_DEMAND(type != nullptr && values.size() == type->fields.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    requireRule("trajectory." + type->fields[i].key, type->fields[i].rule, values[i]);
}

std::unique_ptr<Trajectory> TrajectorySpec::make() const {
  validate();
  return type->make(values);
}

}  // namespace wmr
