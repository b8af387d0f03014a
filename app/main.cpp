// wmr-tuner: the one place that wires options to the runner.
//
// Exit codes: 0 success; 1 the report was written but some case diverged; 2 bad input or an
// I/O error (one line on stderr, nothing half-written).

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <set>
#include <stdexcept>

#include <QCoreApplication>

#include "command_line.hpp"
#include "headless_report.hpp"
#include "scenario_catalog.hpp"

namespace {

int fail(const std::string& message) {
  std::fprintf(stderr, "wmr-tuner: %s\n", message.c_str());
  return 2;
}

int run(const QCoreApplication& app) {
  using namespace wmr;
  const CommandLine cl = parseCommandLine(app.arguments());
  if (cl.help) {
    std::cout << cl.help_text;
    return 0;
  }
  if (cl.version) {
    std::cout << "wmr-tuner " << WMR_VERSION << '\n';
    return 0;
  }
  const ScenarioCatalog catalog(app.applicationDirPath().toStdString());
  if (cl.list_scenarios) {
    for (const Scenario& s : catalog.all()) std::cout << s.name << "\t" << s.description << '\n';
    return 0;
  }
  if (!cl.headless) return fail("the desktop GUI is not part of this build yet; run with --headless (see --help)");

  std::vector<Scenario> scenarios;
  const std::vector<std::string> requested = cl.scenarios.empty() ? std::vector<std::string>{"paper"} : cl.scenarios;
  std::set<std::string> names;
  for (const std::string& r : requested) {
    for (Scenario& s : catalog.resolve(r)) {
      if (!names.insert(s.name).second)
        throw std::invalid_argument("--scenario: the case '" + s.name + "' is given twice");
      applyOverrides(s, cl.overrides);
      scenarios.push_back(std::move(s));
    }
  }
  std::vector<CaseResult> results;
  results.reserve(scenarios.size());
  for (const Scenario& s : scenarios) results.push_back(simulateCase(s));
  return writeHeadlessReport(results, cl.out_dir, WMR_VERSION, std::cout);
}

}  // namespace

int main(int argc, char** argv) {
  QCoreApplication app(argc, argv);
  QCoreApplication::setApplicationName("wmr-tuner");
  QCoreApplication::setApplicationVersion(WMR_VERSION);
  try {
    return run(app);
  } catch (const std::exception& e) {
    return fail(e.what());
  }
}
