// wmr-tuner: the one place that wires options to the runner.
//
// Exit codes: 0 success; 1 the report was written but some case diverged; 2 bad input or an
// I/O error (one line on stderr, nothing half-written).

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <thread>
#include <iostream>
#include <set>
#include <stdexcept>

#include <unistd.h>

#include <QCoreApplication>

#include "command_line.hpp"
#include "headless_report.hpp"
#include "scenario_catalog.hpp"

namespace {

// A signal handler can reach only a global, and only a lock-free atomic is safe to touch there.
std::atomic<bool> g_interrupted{false};
static_assert(std::atomic<bool>::is_always_lock_free);

extern "C" void onInterrupt(int) { g_interrupted.store(true); }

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
  if (cl.tune.enabled) {
    // Ctrl-C stops the tuning cleanly: a watcher turns the flag into a stop request, and the
    // best gains so far still make a report.
    std::stop_source stop;
    std::signal(SIGINT, onInterrupt);
    std::jthread watcher([&stop](std::stop_token done) {
      while (!done.stop_requested()) {
        if (g_interrupted.load()) {
          stop.request_stop();
          return;
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(10));
      }
    });
    results = tuneCases(scenarios, cl.tune, std::cerr, isatty(fileno(stderr)) != 0, stop.get_token());
    watcher.request_stop();
    watcher.join();
    std::signal(SIGINT, SIG_DFL);
  } else {
    for (const Scenario& s : scenarios) results.push_back(simulateCase(s));
  }
  const int code = writeHeadlessReport(results, cl.out_dir, WMR_VERSION, std::cout);
  if (g_interrupted.load()) {
    std::fprintf(stderr, "wmr-tuner: interrupted; the report holds the best gains found so far\n");
    return 130;
  }
  return code;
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
