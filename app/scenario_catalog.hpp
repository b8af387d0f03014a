#pragma once
// Finds the shipped scenarios: installed beside the binary (../share/wmr-tuner/scenarios), in
// the source tree seen from a build folder (../../share/scenarios), or where the build recorded
// the source tree. Plain C++: no Qt.

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "scenario/scenario.hpp"

namespace wmr {

class ScenarioCatalog {
 public:
  /// executable_dir: the folder of the running binary.
  explicit ScenarioCatalog(const std::filesystem::path& executable_dir);

  /// The first folder that holds scenario files, if any.
  std::optional<std::filesystem::path> directory() const { return directory_; }

  /// "paper" → the six cases; a path to a file (or anything ending in .json) → that file;
  /// otherwise a name in the catalogue. Throws std::invalid_argument with one clear line.
  std::vector<Scenario> resolve(const std::string& name_or_file) const;

  /// Every scenario in the catalogue (sorted by name), for --list-scenarios.
  std::vector<Scenario> all() const;

 private:
  std::optional<std::filesystem::path> directory_;
};

}  // namespace wmr
