#include "control/parameters.hpp"

namespace wmr {

std::string parameterNameList() {
  std::string out;
  for (const ParameterSpec& p : kParameters) {
    if (!out.empty()) out += ", ";
    out += p.name;
  }
  return out;
}

}  // namespace wmr
