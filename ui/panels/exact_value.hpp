#pragma once
// A spin box shows its value rounded to its decimals: while the user has not changed it, the
// panels keep the exact value it was given (the paper's 20π s must stay 20π s).

#include <algorithm>
#include <cmath>

#include <QDoubleSpinBox>

namespace wmr::ui {

/// `exact` while the box still shows it rounded, else the box's value.
inline double exactOr(const QDoubleSpinBox* box, double exact) {
  if (box->decimals() > 20) return box->value();  // a NumberBox: it holds the value as given or typed
  const double scale = std::pow(10.0, box->decimals());
  const double shown = std::round(exact * scale) / scale;
  return std::abs(box->value() - shown) <= 1e-12 * std::max(1.0, std::abs(shown)) ? exact : box->value();
}

}  // namespace wmr::ui
