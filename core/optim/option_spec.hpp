#pragma once
// A numeric option of an optimiser as the registry describes it: the command line's
// --optimizer-option, the window's option fields, the session and the report all read this one
// table, so an option added here is everywhere.

#include <map>
#include <string>
#include <vector>

namespace wmr {

struct OptionSpec {
  std::string name;
  std::string description;
  double default_value = 0.0;
  double lower = 0.0;  ///< inclusive
  double upper = 0.0;  ///< inclusive
  bool integer = false;
};

/// Option name → value; an option not in the map has its default.
using OptionValues = std::map<std::string, double>;

/// The value of `name` in values, else its default. `name` must be one of specs.
double optionValue(const std::vector<OptionSpec>& specs, const OptionValues& values, const std::string& name);

/// Throws std::invalid_argument "FIELD.NAME: expected …, got VALUE" for an option that is not in
/// specs, outside its range, or not whole where it must be.
/// The option's field is FIELD + separator + NAME ("optimiser_options.sigma0", "--optimizer-option sigma0").
void validateOptions(const std::vector<OptionSpec>& specs, const OptionValues& values, const std::string& field,
                     const std::string& separator = ".");

}  // namespace wmr
