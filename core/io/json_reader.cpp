#include "io/json_reader.hpp"

#include <cerrno>

#include <cmath>
#include <fstream>
#include <sstream>

#include "common/value_check.hpp"

namespace wmr {

std::string describeJson(const nlohmann::json& value) {
  std::string text = value.dump();
  constexpr std::size_t kMax = 60;
  if (text.size() > kMax) text = text.substr(0, kMax) + "…";
  if (value.is_object()) return "an object " + text;
  if (value.is_array()) return "an array " + text;
  return text;
}

JsonObjectReader::JsonObjectReader(const nlohmann::json& value, std::string path)
    : value_(value), path_(std::move(path)) {
  if (!value_.is_object()) throwInvalid(path_.empty() ? "(top level)" : path_, "an object", describeJson(value_));
}

std::string JsonObjectReader::pathOf(const std::string& key) const {
  return path_.empty() ? key : path_ + "." + key;
}

const nlohmann::json& JsonObjectReader::get(const std::string& key, const char* expected) {
  known_.insert(key);
  const auto it = value_.find(key);
  if (it == value_.end()) {
    throw std::invalid_argument(pathOf(key) + ": missing (expected " + expected + ")");
  }
  return *it;
}

double JsonObjectReader::number(const std::string& key) {
  const nlohmann::json& v = get(key, "a number");
  if (!v.is_number()) throwInvalid(pathOf(key), "a number", describeJson(v));
  const double d = v.get<double>();
  requireFinite(pathOf(key), d);
  return d;
}

std::optional<double> JsonObjectReader::optionalNumber(const std::string& key) {
  if (!has(key)) {
    known_.insert(key);
    return std::nullopt;
  }
  return number(key);
}

std::optional<std::uint64_t> JsonObjectReader::optionalWholeNumber(const std::string& key, std::uint64_t lowest,
                                                                   std::uint64_t highest, const std::string& expected) {
  const std::optional<double> v = optionalNumber(key);
  if (!v) return std::nullopt;
  if (*v < static_cast<double>(lowest) || *v > static_cast<double>(highest) || *v != std::floor(*v))
    throwInvalid(pathOf(key), expected, formatNumber(*v));
  return static_cast<std::uint64_t>(*v);
}

std::string JsonObjectReader::string(const std::string& key) {
  const nlohmann::json& v = get(key, "a string");
  if (!v.is_string()) throwInvalid(pathOf(key), "a string", describeJson(v));
  std::string s = v.get<std::string>();
  if (s.empty()) throwInvalid(pathOf(key), "a non-empty string", "\"\"");
  return s;
}

std::optional<std::string> JsonObjectReader::optionalString(const std::string& key) {
  if (!has(key)) {
    known_.insert(key);
    return std::nullopt;
  }
  return string(key);
}

JsonObjectReader JsonObjectReader::object(const std::string& key) {
  const nlohmann::json& v = get(key, "an object");
  return JsonObjectReader(v, pathOf(key));
}

const nlohmann::json* JsonObjectReader::optionalValue(const std::string& key) {
  known_.insert(key);
  const auto it = value_.find(key);
  return it == value_.end() ? nullptr : &*it;
}

namespace {
/// Thrown from the parser's callback to stop at the first level past kMaxJsonDepth.
struct TooDeep {};
}  // namespace

nlohmann::json parseJsonText(const std::string& text) {
  // The callback sees every value with its depth before it is stored, so a hostile nesting is
  // refused at level kMaxJsonDepth + 1, long before recursion in the parser or in a destructor
  // could exhaust the stack.
  const nlohmann::json::parser_callback_t guard = [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
    if (depth >= static_cast<int>(kMaxJsonDepth)) throw TooDeep{};  // depth counts from 0
    return true;
  };
  try {
    return nlohmann::json::parse(text, guard);
  } catch (const TooDeep&) {
    throw std::invalid_argument("nested deeper than " + std::to_string(kMaxJsonDepth) +
                                " levels (the files of this program need fewer than 10)");
  } catch (const nlohmann::json::exception& e) {
    // parse_error, and out_of_range for a number that overflows a double (1e400): found by fuzzing.
    throw std::invalid_argument("not valid JSON (" + std::string(e.what()) + ")");
  }
}

nlohmann::json readJsonFile(const std::filesystem::path& file, const std::string& what) {
  const std::string name = shortened(file.string());
  std::error_code ec;
  const auto size = std::filesystem::file_size(file, ec);
  if (!ec && size > kMaxJsonFileBytes)
    throw std::invalid_argument(name + ": the " + what + " file is " + std::to_string(size) + " bytes, more than the " +
                                std::to_string(kMaxJsonFileBytes) + " any of this program's files needs");
  errno = 0;
  std::ifstream in(file, std::ios::binary);
  const int open_error = errno;
  if (!in)
    throw std::invalid_argument(name + ": cannot open the " + what + " file (" +
                                (open_error != 0 ? systemReason(open_error) : std::string("cannot be read")) + ")");
  if (std::filesystem::is_directory(file, ec))
    throw std::invalid_argument(name + ": cannot open the " + what + " file (it is a folder)");
  std::ostringstream text;
  text << in.rdbuf();
  try {
    return parseJsonText(text.str());
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(name + ": " + e.what());
  }
}

std::optional<JsonObjectReader> JsonObjectReader::optionalObject(const std::string& key) {
  if (!has(key)) {
    known_.insert(key);
    return std::nullopt;
  }
  return object(key);
}

void JsonObjectReader::finish() const {
  for (auto it = value_.begin(); it != value_.end(); ++it) {
    if (known_.count(it.key()) == 0) {
      std::string expected;
      for (const auto& k : known_) expected += (expected.empty() ? "" : ", ") + k;
      throw std::invalid_argument(pathOf(it.key()) + ": unknown key (expected one of " + expected + ")");
    }
  }
}

}  // namespace wmr
