#pragma once
// Template bodies of sim/integrators.hpp.

#include <algorithm>
#include <cmath>

namespace wmr {

inline DormandPrince::DormandPrince(const AdaptiveTolerance& tol, double initial_step_s)
    : tol_(tol), proposal_(initial_step_s) {}

template <class Rhs>
bool DormandPrince::integrateAt(const Rhs& f, PlantState& y, double t_start, double span) {
  // Dormand & Prince (1980) coefficients.
  constexpr double a21 = 1.0 / 5.0;
  constexpr double a31 = 3.0 / 40.0, a32 = 9.0 / 40.0;
  constexpr double a41 = 44.0 / 45.0, a42 = -56.0 / 15.0, a43 = 32.0 / 9.0;
  constexpr double a51 = 19372.0 / 6561.0, a52 = -25360.0 / 2187.0, a53 = 64448.0 / 6561.0,
                   a54 = -212.0 / 729.0;
  constexpr double a61 = 9017.0 / 3168.0, a62 = -355.0 / 33.0, a63 = 46732.0 / 5247.0,
                   a64 = 49.0 / 176.0, a65 = -5103.0 / 18656.0;
  constexpr double b1 = 35.0 / 384.0, b3 = 500.0 / 1113.0, b4 = 125.0 / 192.0,
                   b5 = -2187.0 / 6784.0, b6 = 11.0 / 84.0;
  // b − b̂: the difference of the 5th- and 4th-order weights gives the error estimate.
  constexpr double d1 = 71.0 / 57600.0, d3 = -71.0 / 16695.0, d4 = 71.0 / 1920.0,
                   d5 = -17253.0 / 339200.0, d6 = 22.0 / 525.0, d7 = -1.0 / 40.0;
  constexpr double kSafety = 0.9, kMinFactor = 0.2, kMaxFactor = 5.0;

  const double min_step = span * 1e-12;
  double t = 0.0;
  constexpr double c2 = 1.0 / 5.0, c3 = 3.0 / 10.0, c4 = 4.0 / 5.0, c5 = 8.0 / 9.0;
  constexpr int kMeasured = 5;  // x, y, θ, v, ω: the distance rolled is left out of the error
  PlantState k1 = f(t_start, y);
  ++evaluations_;
  while (t < span) {
    const bool clipped = proposal_ >= span - t;
    double h = clipped ? span - t : proposal_;
    // Avoid a sliver of a last step: stretch this one to the end instead, by at most 1 % (a
    // step just rejected shrank by a factor below 0.9, so it is never stretched back to the size
    // that failed: a last step that failed while stretched was tried again forever).
    const double rest = span - t - h;
    const bool last = rest <= 1e-9 * span && rest <= 0.01 * h;
    if (last) h = span - t;

    const double ts = t_start + t;
    const PlantState k2 = f(ts + c2 * h, y + h * (a21 * k1));
    const PlantState k3 = f(ts + c3 * h, y + h * (a31 * k1 + a32 * k2));
    const PlantState k4 = f(ts + c4 * h, y + h * (a41 * k1 + a42 * k2 + a43 * k3));
    const PlantState k5 = f(ts + c5 * h, y + h * (a51 * k1 + a52 * k2 + a53 * k3 + a54 * k4));
    const PlantState k6 = f(ts + h, y + h * (a61 * k1 + a62 * k2 + a63 * k3 + a64 * k4 + a65 * k5));
    const PlantState y_new = y + h * (b1 * k1 + b3 * k3 + b4 * k4 + b5 * k5 + b6 * k6);
    const PlantState k7 = f(ts + h, y_new);  // first stage of the next step (FSAL)
    evaluations_ += 6;

    const PlantState err = h * (d1 * k1 + d3 * k3 + d4 * k4 + d5 * k5 + d6 * k6 + d7 * k7);
    double err_norm = 0.0;
    for (int i = 0; i < kMeasured; ++i) {
      const double scale = tol_.abs + tol_.rel * std::max(std::abs(y[i]), std::abs(y_new[i]));
      err_norm = std::max(err_norm, std::abs(err[i]) / scale);
    }
    if (!std::isfinite(err_norm) || !y_new.allFinite()) {
      // Shrink hard; if the step collapses the solution is not finite any more.
      proposal_ = h * kMinFactor;
      ++rejected_;
      if (proposal_ < min_step) return false;
      continue;
    }
    const double factor =
        err_norm == 0.0 ? kMaxFactor
                        : std::clamp(kSafety * std::pow(err_norm, -0.2), kMinFactor, kMaxFactor);
    if (err_norm <= 1.0) {
      t = last ? span : t + h;
      y = y_new;
      k1 = k7;
      // A step clipped to the interval's end says little about the step the solution allows:
      // never let it shrink the proposal.
      proposal_ = clipped ? std::max(proposal_, h * factor) : h * factor;
    } else {
      proposal_ = h * std::min(1.0, factor);
      ++rejected_;
      if (proposal_ < min_step) return false;
    }
  }
  return true;
}

}  // namespace wmr
