#include "control/gains.hpp"

#include <string>

#include "common/value_check.hpp"

namespace wmr {

double& Gains::operator[](std::size_t i) {
  switch (i) {
    case 0: return Kp;
    case 1: return Ki;
    case 2: return Kd;
    case 3: return k1;
    case 4: return k2;
    case 5: return k3;
    default: return k4;
  }
}

double Gains::operator[](std::size_t i) const { return const_cast<Gains&>(*this)[i]; }

std::optional<std::size_t> Gains::indexOf(std::string_view name) {
  for (std::size_t i = 0; i < kCount; ++i)
    if (kNames[i] == name) return i;
  return std::nullopt;
}

void Gains::validate(std::string_view prefix) const {
  for (std::size_t i = 0; i < kCount; ++i) {
    const std::string field = std::string(prefix) + "." + std::string(kNames[i]);
    if (i < 3)
      requireNonNegative(field, (*this)[i]);
    else
      requirePositive(field, (*this)[i]);
  }
}

}  // namespace wmr
