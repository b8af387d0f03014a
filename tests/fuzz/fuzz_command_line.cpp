// libFuzzer target: the command line through the real parser and its validation, then the
// overrides applied to a shipped case and checked, as the headless run does before it simulates;
// nothing is simulated or written. The input is split into arguments at NUL bytes (or newlines).
// Built once per list option too (WMR_FUZZ_OPTION): then the whole input is that option's value.

#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>

#include <QCoreApplication>
#include <QRegularExpression>
#include <QStringList>

#include "command_line.hpp"
#include "tuning/optimisers.hpp"
#include "headless_report.hpp"
#include "io/scenario_io.hpp"

namespace {
QCoreApplication* g_app = nullptr;  // QCommandLineParser's help text asks the application for its name
wmr::Scenario g_case;
}  // namespace

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  g_app = new QCoreApplication(*argc, *argv);
  g_case = wmr::loadScenarioFile(std::string(WMR_SOURCE_SCENARIO_DIR) + "/circle-1.json");
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const QString text = QString::fromUtf8(reinterpret_cast<const char*>(data), static_cast<int>(size));
  QStringList args{"wmr-tuner"};
#ifdef WMR_FUZZ_OPTION
  args << "--headless" << "--tune" << QStringLiteral("--" WMR_FUZZ_OPTION) << text;
#else
  for (const QString& a : text.split(QRegularExpression("[\\n\\x00]"))) args << a;
#endif
  try {
    const wmr::CommandLine cl = wmr::parseCommandLine(args);
    wmr::Scenario s = g_case;
    wmr::applyOverrides(s, cl.overrides);
    if (cl.tune) {
      cl.tuning.tuning.validate();
      wmr::validateOptimiserChoice(cl.tuning);
      (void)wmr::makeOptimiser(cl.tuning, wmr::Point(7, 1.0));  // the budget split, nothing run
    }
  } catch (const std::invalid_argument&) {
  }
  return 0;
}
