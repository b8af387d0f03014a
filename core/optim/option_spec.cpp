#include "optim/option_spec.hpp"

#include <cmath>

#include "common/demand.hpp"
#include "common/value_check.hpp"

namespace wmr {

double optionValue(const std::vector<OptionSpec>& specs, const OptionValues& values, const std::string& name) {
  if (const auto it = values.find(name); it != values.end()) return it->second;
  for (const OptionSpec& s : specs)
    if (s.name == name) return s.default_value;
  WMR_DEMAND(false);
  return 0.0;
}

void validateOptions(const std::vector<OptionSpec>& specs, const OptionValues& values, const std::string& field,
                     const std::string& separator) {
  for (const auto& [name, value] : values) {
    const OptionSpec* spec = nullptr;
    std::vector<std::string> names;
    for (const OptionSpec& s : specs) {
      if (s.name == name) spec = &s;
      names.push_back(s.name);
    }
    if (!spec)
      throwInvalid(field, names.empty() ? std::string("no options") : "one of " + alternatives(names), "'" + name + "'");
    const std::string where = field + separator + name;
    const auto bound = [&](double v) {
      return spec->integer ? std::to_string(static_cast<long long>(v)) : formatNumber(v);
    };
    const std::string range = bound(spec->lower) + " to " + bound(spec->upper);
    if (!std::isfinite(value) || value < spec->lower || value > spec->upper)
      throwInvalid(where, (spec->integer ? "a whole number from " : "a number from ") + range, formatNumber(value));
    if (spec->integer && value != std::floor(value))
      throwInvalid(where, "a whole number from " + range, formatNumber(value));
  }
}

}  // namespace wmr
