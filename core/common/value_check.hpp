#pragma once
// User-input checks shared by every part of the core: each throws std::invalid_argument with
// one line naming the field and the offending value, the form every error message takes.

#include <string>
#include <string_view>
#include <vector>

namespace wmr {

/// Formats a double the way every message and report does: shortest text that reads back
/// to the same value ("0.1", "-3", "nan", "inf").
std::string formatNumber(double value);

/// Four significant decimals in scientific notation ("1.9479e-03"), as the tables print MSE.
std::string formatScientific(double value);

/// Four significant digits, as a person reads a peak ("1.101", "0.03909", "1.2e+03").
std::string formatSignificant(double value);

/// A number as a person types it: optional sign, decimal digits with an optional point, an
/// optional exponent ("0.5", "-3", "+.25", "5.", "5e-5", "1E+3"); spaces around it are ignored.
/// Anything else is refused, never read as another number: hexadecimal ("0x10", which strtod
/// reads as 16), "inf" or "nan", a value beyond a double ("1e400") and one that is not zero but
/// would be read as 0 ("1e-400"). Throws std::invalid_argument "FIELD: expected …, got 'TEXT'".
double parseDecimal(std::string_view field, std::string_view text);

/// True when `text` (trimmed) has the shape parseDecimal takes, whatever its magnitude.
bool looksDecimal(std::string_view text);

/// A text as a message shows it: whole up to `most` characters, else its head and tail around
/// "…" (a 120 KB file name is not echoed whole).
std::string shortened(std::string_view text, std::size_t most = 160);

/// A text from a file or a command line as a message quotes it: 'TEXT', with control bytes and
/// bytes that are no UTF-8 shown as \xNN (a binary file's NUL and escape codes would cut or
/// garble the line) and at most `most` characters, then "…" (never inside a character).
std::string quotedText(std::string_view text, std::size_t most = 40);

/// The system's reason for errno `error` ("No such file or directory").
std::string systemReason(int error);

/// A key of a scenario file (and a part of --set's KEY.PATH): 1 … 64 letters, digits and '_'.
bool isFileKey(std::string_view key);

/// "a, b or c": the choices a message lists.
std::string alternatives(const std::vector<std::string>& names);

/// "FIELD: expected WHAT, got VALUE" as std::invalid_argument.
[[noreturn]] void throwInvalid(std::string_view field, std::string_view expected, std::string_view got);

/// What a number read from the user must be; every table of fields (controller parameters,
/// trajectory fields) names one per field, and requireRule() checks it.
enum class ValueRule {
  Finite,           ///< any finite number
  NonNegative,      ///< finite and >= 0
  Positive,         ///< finite and > 0
  FractionalOrder,  ///< in (0, 2): an order of a fractional integral or derivative
};
/// Throws std::invalid_argument "FIELD: expected …, got VALUE" when value breaks the rule.
void requireRule(std::string_view field, ValueRule rule, double value);

/// One number of a registry entry's table (a trajectory type's, a plant effect's): its key in
/// scenario files, with its unit ("radius_m"), as the window labels it ("radius"), its unit
/// ("m"), the value a new entry takes, and its rule.
struct NumberField {
  std::string key;
  std::string label;
  std::string unit;
  double default_value = 0.0;
  ValueRule rule = ValueRule::Finite;
};

/// The entry of a registry table whose `name` is `name`; throws std::invalid_argument
/// "FIELD: expected PREFIXa, b or c, got 'NAME'" listing the table's names.
template <typename Entry>
const Entry& entryNamed(const std::vector<Entry>& entries, std::string_view name, std::string_view field,
                        std::string_view prefix = "") {
  std::vector<std::string> names;
  for (const Entry& e : entries) {
    if (e.name == name) return e;
    names.emplace_back(e.name);
  }
  throwInvalid(field, std::string(prefix) + alternatives(names), "'" + std::string(name) + "'");
}

void requireFinite(std::string_view field, double value);
void requirePositive(std::string_view field, double value);     ///< finite and > 0
void requireNonNegative(std::string_view field, double value);  ///< finite and >= 0

}  // namespace wmr
