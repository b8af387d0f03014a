#include "io/scenario_settings.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "common/value_check.hpp"
#include "io/json_reader.hpp"
#include "io/scenario_io.hpp"
#include "scenario/parameter_paths.hpp"

namespace wmr {

namespace {

constexpr std::size_t kMaxSettingDepth = 8;

}  // namespace

std::string ScenarioSetting::key() const {
  std::string key;
  for (const std::string& part : path) key += (key.empty() ? "" : ".") + part;
  return key;
}

ScenarioSetting parseScenarioSetting(const std::string& text) {
  const auto refuse = [&](const std::string& why) {
    throwInvalid("--set", "KEY.PATH=VALUE (e.g. robot.mass_kg=0.8): " + why,
                 "'" + (text.size() > 80 ? text.substr(0, 80) + "…" : text) + "'");
  };
  const std::size_t eq = text.find('=');
  if (eq == std::string::npos) refuse("no '='");
  ScenarioSetting setting;
  setting.text = text;
  const std::string path = text.substr(0, eq), value = text.substr(eq + 1);
  std::size_t begin = 0;
  while (true) {
    const std::size_t dot = path.find('.', begin);
    const std::string key = path.substr(begin, dot == std::string::npos ? std::string::npos : dot - begin);
    if (!isFileKey(key)) refuse("each key of KEY.PATH is letters, digits and '_'");
    setting.path.push_back(key);
    if (setting.path.size() > kMaxSettingDepth) refuse("at most " + std::to_string(kMaxSettingDepth) + " levels");
    if (dot == std::string::npos) break;
    begin = dot + 1;
  }
  if (value.empty()) refuse("an empty VALUE");
  // A number is checked as typed first: JSON would read 1e-400 as 0 without a word.
  if (looksDecimal(value)) (void)parseDecimal("--set " + path, value);
  try {
    setting.value = parseJsonText(value);
    return setting;
  } catch (const std::invalid_argument& e) {
    const char first = value.front();
    if (first == '{' || first == '[' || first == '"')  // meant as JSON: say where it is wrong
      throw std::invalid_argument("--set " + path + ": the VALUE is " + e.what());
    if (std::isdigit(static_cast<unsigned char>(first)) || first == '-' || first == '+' || first == '.') {
      // A number JSON does not spell (.5, +0.5, 5.) is still a number, as --gains takes it.
      setting.value = parseDecimal("--set " + path, value);
      return setting;
    }
    setting.value = value;  // a bare word: rk45, fopid, a name
    return setting;
  }
}

namespace {

/// A flag whose argument is a built-in object by name, "none" of it, or a JSON file holding one.
ScenarioSetting builtinOrFile(const std::string& key, const std::string& flag, const std::string& name_or_file,
                              const char* builtin_json, const std::string& none_name) {
  ScenarioSetting setting;
  setting.path = {key};
  setting.text = name_or_file;
  setting.flag = flag;
  if (name_or_file == "realistic") {
    setting.value = parseJsonText(builtin_json);
  } else if (name_or_file == none_name) {
    setting.value = nullptr;
  } else {
    const char* article = std::string("aeiou").find(key.front()) != std::string::npos ? "an " : "a ";
    const std::string expected = "realistic, " + none_name + " or a JSON file holding " + article + key + " object";
    std::error_code ec;
    if (!std::filesystem::is_regular_file(name_or_file, ec)) throwInvalid(flag, expected, "'" + name_or_file + "'");
    try {
      setting.value = readJsonFile(name_or_file, key);
    } catch (const std::invalid_argument& e) {
      throw std::invalid_argument(flag + ": " + e.what());
    }
    if (!setting.value.is_object())
      throwInvalid(flag + " " + name_or_file, "a JSON object (the scenario's \"" + key + "\")", describeJson(setting.value));
  }
  return setting;
}

}  // namespace

ScenarioSetting plantSetting(const std::string& name_or_file) {
  return builtinOrFile("plant", "--plant", name_or_file, realisticPlantJson(), "ideal");
}

ScenarioSetting uncertaintySetting(const std::string& name_or_file) {
  return builtinOrFile("uncertainty", "--uncertainty", name_or_file, realisticUncertaintyJson(), "none");
}

ScenarioSetting uncertainParametersSetting(const std::vector<std::string>& items) {
  ScenarioSetting setting;
  setting.path = {"uncertainty", "parameters"};
  setting.flag = "--uncertain";
  setting.value = nlohmann::json::array();
  for (const std::string& item : items) {
    setting.text += (setting.text.empty() ? "" : " --uncertain ") + item;
    const std::size_t eq = item.find('=');
    const std::string expected = "KEY=relative:F, KEY=uniform:LO:HI or KEY=normal:SIGMA[:LO:HI]";
    if (eq == std::string::npos || eq == 0) throwInvalid("--uncertain", expected, "'" + item + "'");
    nlohmann::json p = {{"key", item.substr(0, eq)}};
    std::vector<std::string> parts;  // empty fields kept: normal:0.02:-0.05: has no upper bound
    const std::string rest = item.substr(eq + 1);
    for (std::size_t start = 0;;) {
      const std::size_t colon = rest.find(':', start);
      parts.push_back(rest.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
    const auto number = [&](const std::string& text) {
      if (!looksDecimal(text)) throwInvalid("--uncertain " + item, "numbers in " + expected, "'" + text + "'");
      return parseDecimal("--uncertain " + item, text);
    };
    if (parts.size() == 2 && parts[0] == "relative") {
      p["relative"] = number(parts[1]);
    } else if (parts.size() == 3 && parts[0] == "uniform") {
      p["uniform"] = {number(parts[1]), number(parts[2])};
    } else if ((parts.size() == 2 || parts.size() == 4) && parts[0] == "normal") {
      p["normal"] = number(parts[1]);
      if (parts.size() == 4) {
        if (!parts[2].empty()) p["lower"] = number(parts[2]);
        if (!parts[3].empty()) p["upper"] = number(parts[3]);
      }
    } else {
      throwInvalid("--uncertain", expected, "'" + item + "'");
    }
    setting.value.push_back(std::move(p));
  }
  return setting;
}

namespace {

/// A setting of one number the parameter table has (scenario/parameter_paths.hpp), applied through
/// it; false, with `s` unchanged, for any other (an object, a string, null, a key the table lacks
/// in this scenario, a value outside the number's range).
bool setThroughTable(Scenario& s, const ScenarioSetting& setting) {
  if (!setting.value.is_number()) return false;
  const std::optional<ScenarioParameter> parameter = findParameter(s, setting.key());
  if (!parameter) return false;
  const double value = setting.value.get<double>();
  if (!parameter->info.range.contains(value)) return false;
  parameter->set(s, value);
  return true;
}

}  // namespace

Scenario applyScenarioSettings(const Scenario& scenario, const std::vector<ScenarioSetting>& settings,
                               const Registry& registry) {
  if (settings.empty()) return scenario;
  // Settings of numbers go through the parameter table, with no JSON: the table and the file mean
  // the same by a key (ParameterPathsTest). Anything else, or a case that is then not valid,
  // takes the file's route from the start, which judges and names every setting as a file's.
  // A plant robot's keys not set are the nominal robot's, as in a file, so its settings come last
  // (the table makes a plant robot from the nominal one as it stands); the order among the
  // settings of one key stays.
  std::vector<ScenarioSetting> ordered = settings;
  std::stable_partition(ordered.begin(), ordered.end(), [](const ScenarioSetting& setting) {
    return !(setting.path.size() > 2 && setting.path[0] == "plant" && setting.path[1] == "robot");
  });
  Scenario typed = scenario;
  if (std::all_of(ordered.begin(), ordered.end(), [&](const ScenarioSetting& setting) { return setThroughTable(typed, setting); })) {
    try {
      typed.validate();
      return typed;
    } catch (const std::invalid_argument&) {
      // The file's route below says which setting and why.
    }
  }
  nlohmann::json j = scenarioToJson(scenario);
  for (const ScenarioSetting& setting : settings) {
    nlohmann::json* node = &j;
    std::string where;
    for (std::size_t i = 0; i + 1 < setting.path.size(); ++i) {
      where += (where.empty() ? "" : ".") + setting.path[i];
      nlohmann::json& child = (*node)[setting.path[i]];
      if (child.is_null()) child = nlohmann::json::object();  // a new object: the reader judges its key
      if (!child.is_object())
        throw std::invalid_argument(setting.flag + " " + setting.text + ": " + where + " is " + describeJson(child) +
                                    ", not an object with keys");
      node = &child;
    }
    // A recorded path's file replaces its samples (the scenario holds them inline), and back.
    if (setting.path.size() == 2 && setting.path[0] == "trajectory" &&
        (setting.path[1] == "file" || setting.path[1] == "samples") && j["trajectory"].is_object())
      j["trajectory"].erase(setting.path[1] == "file" ? "samples" : "file");
    if (setting.value.is_null())
      node->erase(setting.path.back());  // null removes a key: an optional one takes its default
    else
      (*node)[setting.path.back()] = setting.value;
  }
  try {
    return scenarioFromJson(j, registry);
  } catch (const std::invalid_argument& e) {
    // Name the setting behind the error: the last one on the key path the reader names (or above
    // or below it); all of them if none is.
    const std::string message = e.what();
    const std::string key = message.substr(0, message.find(':'));
    const auto related = [&](const ScenarioSetting& setting) {
      const std::string dotted = setting.key();
      const auto under = [](const std::string& a, const std::string& b) {
        return a == b || (a.size() > b.size() && a.compare(0, b.size(), b) == 0 && (a[b.size()] == '.' || a[b.size()] == '['));
      };
      return under(key, dotted) || under(dotted, key);
    };
    std::string named;
    for (auto it = settings.rbegin(); it != settings.rend() && named.empty(); ++it)
      if (related(*it)) named = it->flag + " " + it->text;
    if (named.empty())
      for (const ScenarioSetting& setting : settings) named += (named.empty() ? "" : ", ") + setting.flag + " " + setting.text;
    throw std::invalid_argument(named + ": " + message);
  }
}

}  // namespace wmr
