#include "control/controller_type.hpp"

namespace wmr {

ParameterMask parameterMask(std::initializer_list<std::string_view> names) {
  ParameterMask mask{};
  for (const std::string_view name : names) {
    const auto index = parameterIndex(name);
    WMR_DEMAND(index.has_value());
    mask[*index] = true;
  }
  return mask;
}

}  // namespace wmr
