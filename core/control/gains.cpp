#include "control/gains.hpp"

#include <string>

#include "common/demand.hpp"
#include "common/value_check.hpp"

namespace wmr {

double& Gains::operator[](std::size_t i) {
  WMR_DEMAND(i < kCount);
  switch (i) {
    case 0: return Kp;
    case 1: return Ki;
    case 2: return Kd;
    case 3: return k1;
    case 4: return k2;
    case 5: return k3;
    case 6: return k4;
  }
  WMR_DEMAND(false);  // unreachable: i < kCount was demanded
  return k4;
}

double Gains::operator[](std::size_t i) const { return const_cast<Gains&>(*this)[i]; }

void Gains::validate(std::string_view prefix) const {
  for (std::size_t i = 0; i < kCount; ++i)
    requireRule(std::string(prefix) + "." + std::string(kParameters[i].name), kParameters[i].rule, (*this)[i]);
}

}  // namespace wmr
