#include "control/parameters.hpp"

namespace wmr {

std::string parameterNameList(std::string_view separator) {
  std::string out;
  for (const ParameterSpec& p : kParameters) {
    if (!out.empty()) out += separator;
    out += p.name;
  }
  return out;
}

}  // namespace wmr
