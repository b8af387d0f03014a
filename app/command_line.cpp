#include "command_line.hpp"

#include <cmath>
#include <stdexcept>

#include <QCommandLineParser>

#include "control/controller.hpp"
#include "io/value_check.hpp"

namespace wmr {

namespace {

double parsePositive(const QString& flag, const QString& text) {
  bool ok = false;
  const double value = text.trimmed().toDouble(&ok);
  if (!ok || !std::isfinite(value) || value <= 0.0)
    throwInvalid(flag.toStdString(), "a number > 0", "'" + text.toStdString() + "'");
  return value;
}

}  // namespace

std::vector<std::pair<std::size_t, double>> parseGainList(const std::string& text) {
  std::vector<std::pair<std::size_t, double>> out;
  const QStringList items = QString::fromStdString(text).split(',', Qt::SkipEmptyParts);
  if (items.isEmpty()) throwInvalid("--gains", "NAME=VALUE[,NAME=VALUE…]", "'" + text + "'");
  for (const QString& item : items) {
    const int eq = item.indexOf('=');
    const std::string piece = item.trimmed().toStdString();
    if (eq <= 0) throwInvalid("--gains", "NAME=VALUE with NAME one of Kp Ki Kd k1 k2 k3 k4", "'" + piece + "'");
    const std::string name = item.left(eq).trimmed().toStdString();
    const auto index = Gains::indexOf(name);
    if (!index) throwInvalid("--gains", "a gain name among Kp Ki Kd k1 k2 k3 k4", "'" + name + "'");
    bool ok = false;
    const QString value_text = item.mid(eq + 1).trimmed();
    const double value = value_text.toDouble(&ok);
    if (!ok || !std::isfinite(value))
      throwInvalid("--gains " + name, "a finite number", "'" + value_text.toStdString() + "'");
    for (const auto& [i, v] : out)
      if (i == *index) throwInvalid("--gains", "each gain at most once", "'" + name + "' twice");
    out.emplace_back(*index, value);
  }
  return out;
}

CommandLine parseCommandLine(const QStringList& arguments) {
  QCommandLineParser parser;
  parser.setApplicationDescription(
      "WMR Tuner: backstepping + PID trajectory tracking of a differential-drive robot (the paper's "
      "six case studies), simulated and scored.");
  const QCommandLineOption help_opt({"h", "help"}, "Show this help and exit.");
  const QCommandLineOption version_opt({"v", "version"}, "Show the version and exit.");
  const QCommandLineOption headless_opt("headless", "Run without a display: simulate and write the report.");
  const QCommandLineOption scenario_opt(
      "scenario", "Scenario to run: a built-in name (see --list-scenarios), a .json file, or 'paper' for all six "
                  "case studies (the default). Repeatable.",
      "NAME|FILE");
  const QCommandLineOption controller_opt(
      "controller", "Controller: paper-pid (default), velocity-pid, computed-torque, kinematic.", "NAME");
  const QCommandLineOption gains_opt("gains", "Gains to override, e.g. Kp=1,k1=0.3 (the others keep the scenario's).",
                                     "LIST");
  const QCommandLineOption duration_opt("duration", "Simulated time [s] (default: the scenario's).", "S");
  const QCommandLineOption period_opt("sample-period", "Controller sample period T0 [s] (default 0.1).", "S");
  const QCommandLineOption step_opt(
      "step", "Integrator step [s]: RK4 uses the largest step <= S that divides T0 (default 0.01); RK45 starts with it.",
      "S");
  const QCommandLineOption integrator_opt("integrator", "Plant integrator: rk4 (default) or rk45.", "NAME");
  const QCommandLineOption out_opt("out", "Output folder for report.json and the CSVs (default ./out).", "DIR");
  const QCommandLineOption list_opt("list-scenarios", "List the built-in scenarios and exit.");
  parser.addOptions({help_opt, version_opt, headless_opt, scenario_opt, controller_opt, gains_opt, duration_opt,
                     period_opt, step_opt, integrator_opt, out_opt, list_opt});

  if (!parser.parse(arguments)) throw std::invalid_argument(parser.errorText().toStdString());
  if (!parser.positionalArguments().isEmpty())
    throwInvalid("arguments", "options only (see --help)", "'" + parser.positionalArguments().front().toStdString() + "'");

  CommandLine cl;
  cl.help = parser.isSet(help_opt);
  cl.version = parser.isSet(version_opt);
  cl.help_text = parser.helpText().toStdString();
  cl.headless = parser.isSet(headless_opt);
  cl.list_scenarios = parser.isSet(list_opt);
  for (const QString& s : parser.values(scenario_opt)) cl.scenarios.push_back(s.toStdString());
  RunOverrides& o = cl.overrides;
  if (parser.isSet(controller_opt)) {
    o.controller = parser.value(controller_opt).toStdString();
    bool known = false;
    std::string names;
    for (const auto n : kControllerNames) {
      known = known || n == *o.controller;
      names += (names.empty() ? "" : ", ") + std::string(n);
    }
    if (!known) throwInvalid("--controller", "one of " + names, "'" + *o.controller + "'");
  }
  if (parser.isSet(gains_opt)) o.gains = parseGainList(parser.value(gains_opt).toStdString());
  if (parser.isSet(duration_opt)) o.duration_s = parsePositive("--duration", parser.value(duration_opt));
  if (parser.isSet(period_opt)) o.sample_period_s = parsePositive("--sample-period", parser.value(period_opt));
  if (parser.isSet(step_opt)) o.step_s = parsePositive("--step", parser.value(step_opt));
  if (parser.isSet(integrator_opt))
    o.integrator = parseIntegrator(parser.value(integrator_opt).toStdString(), "--integrator");
  if (parser.isSet(out_opt)) {
    cl.out_dir = parser.value(out_opt).toStdString();
    if (cl.out_dir.empty()) throwInvalid("--out", "a folder", "''");
  }
  return cl;
}

}  // namespace wmr
