#include "common/value_check.hpp"

#include "common/demand.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace wmr {

std::string formatNumber(double value) {
  if (std::isnan(value)) return "nan";
  if (std::isinf(value)) return value > 0 ? "inf" : "-inf";
  std::array<char, 32> buffer{};
  const auto result = std::to_chars(buffer.data(), buffer.data() + buffer.size(), value);
  return std::string(buffer.data(), result.ptr);
}

std::string formatScientific(double value) {
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.4e", value);
  return buffer.data();
}

std::string formatSignificant(double value) {
  std::array<char, 32> buffer{};
  std::snprintf(buffer.data(), buffer.size(), "%.4g", value);
  return buffer.data();
}

std::string alternatives(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

void throwInvalid(std::string_view field, std::string_view expected, std::string_view got) {
  std::string message(field);
  message += ": expected ";
  message += expected;
  message += ", got ";
  message += got;
  throw std::invalid_argument(message);
}

void requireFinite(std::string_view field, double value) {
  if (!std::isfinite(value)) throwInvalid(field, "a finite number", formatNumber(value));
}

void requirePositive(std::string_view field, double value) {
  if (!std::isfinite(value) || value <= 0.0) throwInvalid(field, "a number > 0", formatNumber(value));
}

void requireNonNegative(std::string_view field, double value) {
  if (!std::isfinite(value) || value < 0.0) throwInvalid(field, "a number >= 0", formatNumber(value));
}

void requireRule(std::string_view field, ValueRule rule, double value) {
  switch (rule) {
    case ValueRule::Finite: return requireFinite(field, value);
    case ValueRule::NonNegative: return requireNonNegative(field, value);
    case ValueRule::Positive: return requirePositive(field, value);
    case ValueRule::FractionalOrder:
      if (!(value > 0.0 && value < 2.0)) throwInvalid(field, "a number in (0, 2)", formatNumber(value));
      return;
  }
  WMR_DEMAND(false);
}

}  // namespace wmr
