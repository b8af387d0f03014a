#pragma once
// The values of every tunable parameter of kParameters (control/parameters.hpp) by index: the
// seven gains in the paper's order, then the FOPID's orders λ and μ (with its memory length,
// which is a setting, not tuned).

#include <cstddef>

#include "common/demand.hpp"
#include "control/fractional.hpp"
#include "control/gains.hpp"
#include "control/parameters.hpp"

namespace wmr {

struct ControllerParams {
  Gains gains;
  FractionalParams fractional;

  static constexpr std::size_t kCount = kParameters.size();
  static constexpr std::size_t kLambda = Gains::kCount, kMu = Gains::kCount + 1;
  static_assert(kCount == Gains::kCount + 2 && kParameters[kLambda].name == "lambda" && kParameters[kMu].name == "mu");

  double get(std::size_t i) const {
    WMR_DEMAND(i < kCount);
    return i < Gains::kCount ? gains[i] : i == kLambda ? fractional.lambda : fractional.mu;
  }
  void set(std::size_t i, double value) {
    WMR_DEMAND(i < kCount);
    if (i < Gains::kCount)
      gains[i] = value;
    else if (i == kLambda)
      fractional.lambda = value;
    else
      fractional.mu = value;
  }
  bool operator==(const ControllerParams&) const = default;
};

/// One flag per parameter of kParameters.
using ParameterMask = std::array<bool, ControllerParams::kCount>;

}  // namespace wmr
