#pragma once
// Strict reading of a JSON object: every error names the key path and the value, e.g.
// "trajectory.period_s: expected a number > 0, got -3"; keys the schema does not know are errors,
// so a typo never passes silently as a default.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <set>
#include <string>

#include <nlohmann/json.hpp>

namespace wmr {

class JsonObjectReader {
 public:
  /// Throws if value is not an object. path is "" at the top level.
  JsonObjectReader(const nlohmann::json& value, std::string path);

  double number(const std::string& key);                 ///< required, finite
  std::optional<double> optionalNumber(const std::string& key);
  /// Optional, a whole number in [lowest, highest]; else throws "<path>: expected <expected>, got V".
  std::optional<std::uint64_t> optionalWholeNumber(const std::string& key, std::uint64_t lowest, std::uint64_t highest,
                                                   const std::string& expected);
  std::string string(const std::string& key);            ///< required, non-empty
  std::optional<std::string> optionalString(const std::string& key);
  JsonObjectReader object(const std::string& key);       ///< required
  std::optional<JsonObjectReader> optionalObject(const std::string& key);
  /// The value as it is (for arrays and booleans the caller checks); optional: nullptr if absent.
  const nlohmann::json* optionalValue(const std::string& key);
  bool has(const std::string& key) const { return value_.contains(key); }

  std::string pathOf(const std::string& key) const;
  const std::string& path() const { return path_; }  ///< "" at the top level
  /// Throws on the first key that was never read.
  void finish() const;

 private:
  const nlohmann::json& get(const std::string& key, const char* expected);

  const nlohmann::json& value_;
  std::string path_;
  std::set<std::string> known_;
};

/// Limits on what a JSON reader accepts: scenarios and sessions nest 4 levels and weigh a few KB.
inline constexpr std::size_t kMaxJsonDepth = 64;
inline constexpr std::uintmax_t kMaxJsonFileBytes = 16u << 20;  ///< 16 MiB

/// Parses JSON text, refusing more than kMaxJsonDepth levels of nesting; throws
/// std::invalid_argument "not valid JSON (…)" or "nested deeper than 64 levels …".
nlohmann::json parseJsonText(const std::string& text);

/// Reads and parses a JSON file (at most kMaxJsonFileBytes); throws std::invalid_argument
/// "FILE: cannot open the WHAT file", "FILE: not valid JSON (…)" or "FILE: nested deeper …".
nlohmann::json readJsonFile(const std::filesystem::path& file, const std::string& what);

/// A JSON value as it appears in messages (strings quoted, long values cut).
std::string describeJson(const nlohmann::json& value);

}  // namespace wmr
