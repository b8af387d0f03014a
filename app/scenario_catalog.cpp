#include "scenario_catalog.hpp"

#include <algorithm>
#include <stdexcept>

#include "io/scenario_io.hpp"

namespace wmr {

namespace fs = std::filesystem;

ScenarioCatalog::ScenarioCatalog(const fs::path& executable_dir) {
  const std::vector<fs::path> candidates = {
      executable_dir / ".." / WMR_INSTALL_SCENARIO_REL,
      executable_dir / ".." / ".." / "share" / "scenarios",
      fs::path(WMR_SOURCE_SCENARIO_DIR),
  };
  for (const fs::path& dir : candidates) {
    std::error_code ec;
    if (fs::is_regular_file(dir / (std::string(kPaperCases.front()) + ".json"), ec)) {
      directory_ = fs::weakly_canonical(dir, ec);
      if (ec) directory_ = dir;
      return;
    }
  }
}

std::vector<Scenario> ScenarioCatalog::resolve(const std::string& name_or_file) const {
  if (name_or_file == "paper") {
    std::vector<Scenario> out;
    for (const std::string_view name : kPaperCases) out.push_back(resolve(std::string(name)).front());
    return out;
  }
  std::error_code ec;
  const fs::path as_path(name_or_file);
  if (as_path.extension() == ".json" || fs::is_regular_file(as_path, ec)) return loadScenarioSource(as_path);
  if (!directory_)
    throw std::invalid_argument("--scenario: no scenario folder found beside the program; give a .json file");
  const fs::path file = *directory_ / (name_or_file + ".json");
  if (!fs::is_regular_file(file, ec)) {
    std::string known;
    for (const Scenario& s : all()) known += (known.empty() ? "" : ", ") + s.name;
    throw std::invalid_argument("--scenario: expected paper, a .json file or one of " + known + ", got '" +
                                name_or_file + "'");
  }
  return {loadScenarioFile(file)};
}

std::vector<Scenario> ScenarioCatalog::all() const {
  std::vector<Scenario> out;
  if (!directory_) return out;
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(*directory_))
    if (entry.path().extension() == ".json") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  for (const fs::path& f : files) out.push_back(loadScenarioFile(f));
  return out;
}

}  // namespace wmr
