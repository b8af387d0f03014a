#include "model/plant_effect.hpp"

#include "common/demand.hpp"

namespace wmr {

EffectSpec EffectSpec::defaults(std::shared_ptr<const PlantEffectType> type) {
  WMR_DEMAND(type != nullptr);
  EffectSpec spec{std::move(type), {}};
  for (const NumberField& f : spec.type->fields) spec.values.push_back(f.default_value);
  return spec;
}

void EffectSpec::validate() const {
  WMR_DEMAND(type != nullptr && values.size() == type->fields.size());
  for (std::size_t i = 0; i < values.size(); ++i)
    requireRule("plant." + type->name + "." + type->fields[i].key, type->fields[i].rule, values[i]);
}

std::vector<EffectLine> EffectSpec::lines(const RobotParams& plant_robot) const {
  if (!type->lines) return {};
  return type->lines(values, plant_robot);
}

}  // namespace wmr
