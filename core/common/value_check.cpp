#include "common/value_check.hpp"

#include <cctype>

#include "common/demand.hpp"

#include <array>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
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

bool isFileKey(std::string_view key) {
  if (key.empty() || key.size() > 64) return false;
  for (const char c : key)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_')) return false;
  return true;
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

namespace {

std::string_view trimmed(std::string_view text) {
  while (!text.empty() && (text.front() == ' ' || text.front() == '\t')) text.remove_prefix(1);
  while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
  return text;
}

bool isDigit(char c) { return c >= '0' && c <= '9'; }

}  // namespace

std::string shortened(std::string_view text, std::size_t most) {
  if (text.size() <= most) return std::string(text);
  const std::size_t head = most * 2 / 3, tail = most - head;
  return std::string(text.substr(0, head)) + "…" + std::string(text.substr(text.size() - tail));
}

std::string quotedText(std::string_view text, std::size_t most) {
  std::string out = "'";
  std::size_t shown = 0, i = 0;
  const auto hex = [&](unsigned char c) {
    static const char digits[] = "0123456789abcdef";
    out += "\\x";
    out += digits[c >> 4];
    out += digits[c & 15];
  };
  while (i < text.size() && shown < most) {
    const auto c = static_cast<unsigned char>(text[i]);
    // The length of a well-formed UTF-8 sequence starting here (0: none): no overlong form, no
    // surrogate, nothing above U+10FFFF (the second byte's range depends on the first).
    std::size_t length = c < 0x80 ? 1 : (c & 0xE0) == 0xC0 && c >= 0xC2 ? 2 : (c & 0xF0) == 0xE0 ? 3 : (c & 0xF8) == 0xF0 && c <= 0xF4 ? 4 : 0;
    for (std::size_t k = 1; k < length; ++k)
      if (i + k >= text.size() || (static_cast<unsigned char>(text[i + k]) & 0xC0) != 0x80) length = 0;
    if (length >= 3) {
      const auto second = static_cast<unsigned char>(text[i + 1]);
      const bool bad = (c == 0xE0 && second < 0xA0) || (c == 0xED && second >= 0xA0) || (c == 0xF0 && second < 0x90) ||
                       (c == 0xF4 && second >= 0x90);
      if (bad) length = 0;
    }
    if (length == 1 && (c < 0x20 || c == 0x7F)) length = 0;
    if (length == 0) {
      hex(c);
      ++i;
    } else {
      out.append(text.substr(i, length));
      i += length;
    }
    ++shown;
  }
  if (i < text.size()) out += "…";
  return out + "'";
}

std::string systemReason(int error) { return std::strerror(error); }

bool looksDecimal(std::string_view text) {
  text = trimmed(text);
  std::size_t i = 0;
  if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
  std::size_t digits = 0;
  while (i < text.size() && isDigit(text[i])) ++i, ++digits;
  if (i < text.size() && text[i] == '.') {
    ++i;
    while (i < text.size() && isDigit(text[i])) ++i, ++digits;
  }
  if (digits == 0) return false;
  if (i < text.size() && (text[i] == 'e' || text[i] == 'E')) {
    ++i;
    if (i < text.size() && (text[i] == '+' || text[i] == '-')) ++i;
    std::size_t exponent_digits = 0;
    while (i < text.size() && isDigit(text[i])) ++i, ++exponent_digits;
    if (exponent_digits == 0) return false;
  }
  return i == text.size();
}

double parseDecimal(std::string_view field, std::string_view text) {
  const std::string shown = quotedText(text, 64);
  const std::string_view t = trimmed(text);
  if (!looksDecimal(t)) throwInvalid(field, "a decimal number such as 0.5, -3 or 5e-5", shown);
  // from_chars takes no '+'; the shape is checked, so what it reads is the whole text.
  const std::string_view digits = t.front() == '+' ? t.substr(1) : t;
  double value = 0.0;
  const auto [end, error] = std::from_chars(digits.data(), digits.data() + digits.size(), value);
  if (error == std::errc::result_out_of_range) {
    // Out of range both ways: beyond a double, or not zero but below the smallest one.
    bool nonzero_mantissa = false;
    for (const char c : digits) {
      if (c == 'e' || c == 'E') break;
      if (c >= '1' && c <= '9') nonzero_mantissa = true;
    }
    const std::size_t e = digits.find_first_of("eE");
    const bool tiny = nonzero_mantissa && e != std::string_view::npos && digits.substr(e + 1).front() == '-';
    throwInvalid(field, tiny ? "0 or a number of magnitude >= 4.9e-324 (smaller ones read as 0)"
                             : "a number of magnitude <= 1.8e308 (a double's largest)",
                 shown);
  }
  if (error != std::errc() || end != digits.data() + digits.size())
    throwInvalid(field, "a decimal number such as 0.5, -3 or 5e-5", shown);
  return value;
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
