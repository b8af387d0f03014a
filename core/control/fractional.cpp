#include "control/fractional.hpp"

#include <cmath>
#include <string>

#include "common/value_check.hpp"

namespace wmr {

void FractionalParams::validate(std::string_view prefix) const {
  const std::string p(prefix);
  requireRule(p + ".lambda", ValueRule::FractionalOrder, lambda);
  requireRule(p + ".mu", ValueRule::FractionalOrder, mu);
  if (memory < 1 || memory > kMaxMemory) throwInvalid(p + ".memory", memoryExpected(), std::to_string(memory));
}

std::string FractionalParams::memoryExpected() {
  return "a whole number of samples from 1 to " + std::to_string(kMaxMemory);
}

std::size_t FractionalParams::memoryFrom(double samples, std::string_view field) {
  if (!(samples >= 1.0 && samples <= static_cast<double>(kMaxMemory)) || std::floor(samples) != samples)
    throwInvalid(field, memoryExpected(), formatNumber(samples));
  return static_cast<std::size_t>(samples);
}

std::vector<double> grunwaldLetnikovWeights(double alpha, std::size_t count) {
  std::vector<double> w(count);
  if (count == 0) return w;
  w[0] = 1.0;
  for (std::size_t j = 1; j < count; ++j) w[j] = w[j - 1] * (1.0 - (alpha + 1.0) / static_cast<double>(j));
  return w;
}

}  // namespace wmr
