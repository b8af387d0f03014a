#include "command_line.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <QCommandLineParser>

#include "scenario/registry.hpp"
#include "tuning/objectives.hpp"
#include "tuning/optimisers.hpp"
#include "common/value_check.hpp"

namespace wmr {

namespace {

constexpr std::size_t kMaxFrames = 1000;
constexpr double kMaxFramePixels = 1e9;

/// The flag's number as typed (common/value_check.hpp: never another number than the text).
double parseNumber(const std::string& flag, const QString& text) { return parseDecimal(flag, text.toStdString()); }

double parsePositive(const QString& flag, const QString& text) {
  const double value = parseNumber(flag.toStdString(), text);
  if (value <= 0.0) throwInvalid(flag.toStdString(), "a number > 0", "'" + text.toStdString() + "'");
  return value;
}

std::size_t parseCount(const QString& flag, const QString& text, std::size_t most = 1000000) {
  bool ok = false;
  const qlonglong value = text.trimmed().toLongLong(&ok);
  if (!ok || value < 1 || static_cast<unsigned long long>(value) > most)
    throwInvalid(flag.toStdString(), "a whole number from 1 to " + std::to_string(most), "'" + text.toStdString() + "'");
  return static_cast<std::size_t>(value);
}

double parseNonNegative(const QString& flag, const QString& text) {
  const double value = parseNumber(flag.toStdString(), text);
  if (value < 0.0) throwInvalid(flag.toStdString(), "a number >= 0", "'" + text.toStdString() + "'");
  return value;
}

std::size_t gainIndex(const std::string& flag, const std::string& name) {
  const auto index = parameterIndex(name);
  if (!index) throwInvalid(flag, "a gain name among " + parameterNameList(" "), "'" + name + "'");
  return *index;
}

/// "paper-pid (default), velocity-pid, …": a registry's names for the help text.
template <typename Entries, typename Name>
QString namesWithDefault(const Entries& entries, Name name) {
  QString out;
  for (const auto& e : entries)
    out += (out.isEmpty() ? "" : ", ") + QString::fromStdString(std::string(name(e))) + (out.isEmpty() ? " (default)" : "");
  return out;
}

}  // namespace

ParameterMask parseGainMask(const std::string& text) {
  ParameterMask mask{};
  const QStringList items = QString::fromStdString(text).split(',', Qt::SkipEmptyParts);
  if (items.isEmpty()) throwInvalid("--tune-gains", "a list such as Kp,k1,k4", "'" + text + "'");
  for (const QString& item : items) {
    const std::string name = item.trimmed().toStdString();
    const std::size_t index = gainIndex("--tune-gains", name);
    if (mask[index]) throwInvalid("--tune-gains", "each gain at most once", "'" + name + "' twice");
    mask[index] = true;
  }
  return mask;
}

void parseGainBounds(const std::string& text, GainBounds& bounds) {
  const QStringList items = QString::fromStdString(text).split(',', Qt::SkipEmptyParts);
  if (items.isEmpty()) throwInvalid("--bounds", "NAME=LOW:HIGH[,…]", "'" + text + "'");
  for (const QString& item : items) {
    const int eq = item.indexOf('='), colon = item.indexOf(':');
    if (eq <= 0 || colon < eq)
      throwInvalid("--bounds", "NAME=LOW:HIGH, e.g. k1=0.1:20", "'" + item.trimmed().toStdString() + "'");
    const std::string name = item.left(eq).trimmed().toStdString();
    const std::size_t index = gainIndex("--bounds", name);
    const double low = parseNumber("--bounds " + name + " LOW", item.mid(eq + 1, colon - eq - 1));
    const double high = parseNumber("--bounds " + name + " HIGH", item.mid(colon + 1));
    bounds.lower[index] = low;
    bounds.upper[index] = high;
  }
  try {
    bounds.validate();
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--") + e.what());
  }
}

std::vector<std::pair<std::size_t, double>> parseGainList(const std::string& text) {
  std::vector<std::pair<std::size_t, double>> out;
  const QStringList items = QString::fromStdString(text).split(',', Qt::SkipEmptyParts);
  if (items.isEmpty()) throwInvalid("--gains", "NAME=VALUE[,NAME=VALUE…]", "'" + text + "'");
  for (const QString& item : items) {
    const int eq = item.indexOf('=');
    const std::string piece = item.trimmed().toStdString();
    if (eq <= 0) throwInvalid("--gains", "NAME=VALUE with NAME one of " + parameterNameList(" "), "'" + piece + "'");
    const std::string name = item.left(eq).trimmed().toStdString();
    const auto index = std::optional<std::size_t>(gainIndex("--gains", name));
    const double value = parseNumber("--gains " + name, item.mid(eq + 1));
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
      "scenario", "Scenario to run: a built-in name (see --list-scenarios), a .json file, a report.json of an earlier "
                  "run (its every case, with its gains), or 'paper' for all six case studies (the default). Repeatable.",
      "NAME|FILE");
  const Registry& registry = builtinRegistry();
  const QCommandLineOption controller_opt(
      "controller",
      "Controller: " + namesWithDefault(registry.controllers(), [](const auto& c) { return c->name; }) + ".", "NAME");
  const QCommandLineOption gains_opt("gains", "Gains to override, e.g. Kp=1,k1=0.3 (lambda, mu for fopid; the others keep the scenario's).",
                                     "LIST");
  const QCommandLineOption duration_opt("duration", "Simulated time [s] (default: the scenario's).", "S");
  const QCommandLineOption period_opt("sample-period", "Controller sample period T0 [s] (default 0.1).", "S");
  const QCommandLineOption step_opt(
      "step", "Integrator step [s]: RK4 uses the largest step <= S that divides T0 (default 0.01); RK45 starts with it.",
      "S");
  const QCommandLineOption integrator_opt("integrator", "Plant integrator: rk4 (default) or rk45.", "NAME");
  const QCommandLineOption out_opt("out", "Output folder for the reports, CSVs and figures (default ./out).", "DIR");
  const QCommandLineOption set_opt(
      "set", "Set any key of the scenarios before running, as in a scenario file: e.g. robot.mass_kg=0.8, "
             "simulation.integrator=rk45 (VALUE is JSON; a bare word is a string). Repeatable; applied in order, "
             "before the dedicated flags (--gains, --duration, ...).", "KEY.PATH=VALUE");
  const QCommandLineOption list_opt("list-scenarios", "List the built-in scenarios and exit.");
  const QCommandLineOption tune_opt("tune", "Tune the gains by PSO before the report (each scenario on its own, or --joint).");
  QString presets;
  for (const PsoPresetEntry& e : kPsoPresets)
    presets += (presets.isEmpty() ? "" : "; ") + QString::fromLatin1(e.name.data(), static_cast<int>(e.name.size())) +
               (presets.isEmpty() ? " (default, " : " (") +
               QString::fromLatin1(e.description.data(), static_cast<int>(e.description.size())) + ")";
  const QCommandLineOption preset_opt("preset", "PSO preset: " + presets + ".", "NAME");
  const QCommandLineOption particles_opt("particles", "Swarm size (preset: 50).", "N");
  const QCommandLineOption iterations_opt("iterations", "Iterations, the first evaluation included (preset: 50).", "N");
  const QCommandLineOption c1_opt("c1", "Cognitive coefficient (preset).", "C");
  const QCommandLineOption c2_opt("c2", "Social coefficient (preset).", "C");
  const QCommandLineOption clamp_opt("velocity-clamp", "PSO velocity clamp, a fraction of each range (default 0.2; 0: off).", "F");
  const QCommandLineOption inertia_opt("inertia", "Constant inertia weight w (overrides the preset's schedule).", "W");
  const QCommandLineOption seed_opt("seed", "Random seed (default 1): the same seed gives the same result.", "N");
  const QCommandLineOption threads_opt("threads", "Worker threads (default: all cores).", "N");
  QString objective_help;
  for (const ObjectiveType& o : objectives())
    objective_help += (objective_help.isEmpty() ? "" : "; ") + QString::fromStdString(o.name) +
                      (objective_help.isEmpty() ? " (default)" : "") + ": " + QString::fromStdString(o.description);
  const QCommandLineOption objective_opt("objective", "Tuning objective: " + objective_help + ".", "NAME");
  const QCommandLineOption effort_opt("effort-weight", "Weight of the control effort added to the objective (default 0).", "W");
  const QCommandLineOption mask_opt("tune-gains", "Gains to tune, e.g. k1,k2,k3,k4 (default: all seven).", "LIST");
  const QCommandLineOption bounds_opt("bounds", "Search bounds, e.g. k1=0.1:20,Kp=0.5:2 (others: the defaults).", "LIST");
  QString optimiser_help;
  for (const OptimiserType& o : optimisers())
    optimiser_help += (optimiser_help.isEmpty() ? "" : "; ") + QString::fromStdString(o.name) +
                      (optimiser_help.isEmpty() ? " (default)" : "") + ": " + QString::fromStdString(o.description);
  const QCommandLineOption optimizer_opt("optimizer", "With --tune: the optimiser, " + optimiser_help + ".", "NAME");
  const QCommandLineOption optimizer_option_opt(
      "optimizer-option", "With --optimizer other than pso: one of its options, e.g. members=12, evaluations=2500, "
                          "sigma0=0.3 (docs/tuning.md: every optimiser's options). Repeatable.", "KEY=VALUE");
  QString polish_help;
  for (const PolishMethod& m : polishMethods())
    polish_help += (polish_help.isEmpty() ? "" : ", ") + QString::fromStdString(m.name);
  const QCommandLineOption polish_opt(
      "polish", "With --tune: polish the optimiser's best point with a local method on the last share of the same "
                "budget: " + polish_help + " (default none).", "NAME");
  const QCommandLineOption polish_share_opt("polish-share", "With --polish: its share of the budget, in [0, 1) (default 0.2).", "S");
  const QCommandLineOption polish_step_opt("polish-step", "With --polish: its first step, as a fraction of each range (default 0.05).", "S");
  const QCommandLineOption stall_opt("stall", "Stop a tuning run after N iterations without a relative improvement "
                                              "of 1e-6 of the best fitness (default: off).", "N");
  const QCommandLineOption format_opt("format", "Figure formats, e.g. png,svg,pdf (default png).", "LIST");
  const QCommandLineOption size_opt("size", "Figure size in pixels (default 1200x800).", "WxH");
  const QCommandLineOption dpi_opt("dpi", "Figure resolution (default 150); text keeps its point size.", "N");
  const QCommandLineOption frames_opt("frames", "Also write N robot-view frames along the run, <case>-frame-NNNN.png.", "N");
  const QCommandLineOption no_figures_opt("no-figures", "Write only the reports and CSVs, no figures.");
  const QCommandLineOption compare_opt(
      "compare", "Compare controllers on each scenario, e.g. paper-pid,fopid (the first against the others, as the "
                 "paper's Table 3); with --tune each is tuned with the same budget and seed.", "LIST");
  const QCommandLineOption joint_opt("joint", "With --tune: one gain set for all given scenarios (sum of their scores).");
  // Not "--session": QGuiApplication takes -session/--session (X11 session management) out of the arguments.
  const QCommandLineOption plant_opt(
      "plant", "The simulated robot of every scenario (docs/model.md §10): realistic (friction, disturbance, drive "
               "limits, sensor noise, delay and model error at the levels of docs/real-robot.md), ideal (none), or a JSON file "
               "holding a plant object. Applied before --set.", "NAME|FILE");
  const QCommandLineOption uncertainty_opt(
      "uncertainty", "The uncertainty of every scenario (docs/model.md §11): realistic (mass and inertia ±20 %, wheel "
                     "radius ±3 %, the start pose within 1 cm and 0.02 rad), none, or a JSON file holding an "
                     "uncertainty object. Applied after --plant, before --uncertain and --set.", "NAME|FILE");
  const QCommandLineOption uncertain_opt(
      "uncertain", "An uncertain setting, e.g. plant.robot.mass_kg=relative:0.2, plant.friction.coulomb_Nm="
                   "uniform:0.001:0.003 or initial.theta_rad=normal:0.05[:LO:HI] (centred on the nominal value); "
                   "repeat it for several. Together they replace the scenario's list.", "KEY=DIST");
  const QCommandLineOption sampling_opt("sampling", "How populations are drawn: sobol (default), lhs or random.", "NAME");
  const QCommandLineOption monte_carlo_opt(
      "monte-carlo", "Also simulate each case's gains on N robots sampled from its uncertainty: monte-carlo.md/.json, "
                     "<case>-mc.csv and band figures.", "N");
  const QCommandLineOption robust_opt(
      "robust", "With --tune: tune against K sampled robots (--samples) by their mean, worst or cvar:LEVEL "
                "(the mean of the worst 1 − LEVEL); also tunes on the nominal robot and compares both on a fresh "
                "population (robust.md).", "MODE");
  const QCommandLineOption samples_opt("samples", "With --robust: K, the sampled robots each evaluation scores (default 16).", "K");
  const QCommandLineOption validation_opt(
      "validation-samples", "With --robust: the size of the fresh population both gain sets are checked on (default 1000).", "N");
  const QCommandLineOption session_opt("session-file",
                                       "Window: open this session file (scenario, gains, PSO settings, baseline).", "FILE");
  const QCommandLineOption screenshot_opt(
      "screenshot", "Window: save a PNG of the window once the first run is drawn, then exit.", "FILE");
  parser.addOptions({session_opt, screenshot_opt});
  parser.addOptions({help_opt, version_opt, headless_opt, scenario_opt, plant_opt, set_opt, controller_opt, gains_opt, duration_opt,
                     period_opt, step_opt, integrator_opt, out_opt, list_opt, tune_opt, preset_opt, particles_opt,
                     iterations_opt, c1_opt, c2_opt, inertia_opt, seed_opt, threads_opt, objective_opt, effort_opt,
                     mask_opt, bounds_opt, stall_opt, joint_opt, format_opt, size_opt, dpi_opt, frames_opt,
                     no_figures_opt, compare_opt, uncertainty_opt, uncertain_opt, sampling_opt, monte_carlo_opt,
                     robust_opt, samples_opt, validation_opt, optimizer_opt, optimizer_option_opt, polish_opt,
                     polish_share_opt, polish_step_opt, clamp_opt});

  if (!parser.parse(arguments)) throw std::invalid_argument(parser.errorText().toStdString());
  if (!parser.positionalArguments().isEmpty())
    throwInvalid("arguments", "options only (see --help)", "'" + parser.positionalArguments().front().toStdString() + "'");

  // A flag given twice would keep its last value without a word: only the repeatable ones may be.
  const QStringList found = parser.optionNames();  // each occurrence of each flag
  for (const QCommandLineOption* opt : {&help_opt, &version_opt, &headless_opt, &plant_opt, &controller_opt, &gains_opt,
                                        &duration_opt, &period_opt, &step_opt, &integrator_opt, &out_opt, &list_opt,
                                        &tune_opt, &preset_opt, &particles_opt, &iterations_opt, &c1_opt, &c2_opt,
                                        &inertia_opt, &seed_opt, &threads_opt, &objective_opt, &effort_opt, &mask_opt,
                                        &bounds_opt, &stall_opt, &joint_opt, &format_opt, &size_opt, &dpi_opt,
                                        &frames_opt, &no_figures_opt, &compare_opt, &uncertainty_opt, &sampling_opt,
                                        &monte_carlo_opt, &robust_opt, &samples_opt, &validation_opt, &optimizer_opt,
                                        &polish_opt, &polish_share_opt, &polish_step_opt, &clamp_opt, &session_opt,
                                        &screenshot_opt}) {
    const QStringList names = opt->names();
    const auto count = std::count_if(found.begin(), found.end(), [&](const QString& n) { return names.contains(n); });
    if (count < 2) continue;
    const QStringList values = parser.values(*opt);
    const std::string flag = "--" + names.back().toStdString();
    throwInvalid(flag, "it once (it is not repeatable)",
                 values.size() >= 2 ? "'" + values[0].left(64).toStdString() + "' and '" + values[1].left(64).toStdString() + "'"
                                    : "it " + std::to_string(count) + " times");
  }

  CommandLine cl;
  cl.help = parser.isSet(help_opt);
  cl.version = parser.isSet(version_opt);
  cl.help_text = parser.helpText().toStdString();
  cl.headless = parser.isSet(headless_opt);
  cl.list_scenarios = parser.isSet(list_opt);
  for (const QString& s : parser.values(scenario_opt)) cl.scenarios.push_back(s.toStdString());
  RunOverrides& o = cl.overrides;
  if (parser.isSet(plant_opt)) o.settings.push_back(plantSetting(parser.value(plant_opt).toStdString()));
  if (parser.isSet(uncertainty_opt))
    o.settings.push_back(uncertaintySetting(parser.value(uncertainty_opt).toStdString()));
  if (parser.isSet(uncertain_opt)) {
    std::vector<std::string> items;
    for (const QString& item : parser.values(uncertain_opt)) items.push_back(item.toStdString());
    o.settings.push_back(uncertainParametersSetting(items));
  }
  if (parser.isSet(sampling_opt)) {
    const std::string name = parser.value(sampling_opt).toStdString();
    (void)parseSamplingMethod(name, "--sampling");
    o.settings.push_back({{"uncertainty", "sampling"}, name, name, "--sampling"});
  }
  for (const QString& text : parser.values(set_opt)) o.settings.push_back(parseScenarioSetting(text.toStdString()));
  if (parser.isSet(controller_opt)) {
    const std::string name = parser.value(controller_opt).toStdString();
    o.controller = registry.findController(name);
    if (!o.controller) throwInvalid("--controller", "one of " + registry.controllerNames(), "'" + name + "'");
  }
  if (parser.isSet(gains_opt)) o.gains = parseGainList(parser.value(gains_opt).toStdString());
  if (parser.isSet(duration_opt)) o.duration_s = parsePositive("--duration", parser.value(duration_opt));
  if (parser.isSet(period_opt)) o.sample_period_s = parsePositive("--sample-period", parser.value(period_opt));
  if (parser.isSet(step_opt)) o.step_s = parsePositive("--step", parser.value(step_opt));
  if (parser.isSet(integrator_opt))
    o.integrator = parseIntegrator(parser.value(integrator_opt).toStdString(), "--integrator");
  TuningRequest& t = cl.tuning;
  cl.tune = parser.isSet(tune_opt);
  if (parser.isSet(preset_opt)) t.preset = parsePreset(parser.value(preset_opt).toStdString(), "--preset");
  t.pso = PsoOptions::preset(t.preset);
  if (parser.isSet(particles_opt)) t.pso.particles = parseCount("--particles", parser.value(particles_opt));
  if (parser.isSet(iterations_opt)) t.pso.iterations = parseCount("--iterations", parser.value(iterations_opt));
  if (parser.isSet(c1_opt)) t.pso.c1 = parseNonNegative("--c1", parser.value(c1_opt));
  if (parser.isSet(c2_opt)) t.pso.c2 = parseNonNegative("--c2", parser.value(c2_opt));
  if (parser.isSet(clamp_opt)) t.pso.velocity_clamp = parseNonNegative("--velocity-clamp", parser.value(clamp_opt));
  if (parser.isSet(inertia_opt)) t.pso.inertia = t.pso.inertia_end = parseNonNegative("--inertia", parser.value(inertia_opt));
  if (parser.isSet(seed_opt)) {
    bool ok = false;
    t.seed = parser.value(seed_opt).trimmed().toULongLong(&ok);
    if (!ok) throwInvalid("--seed", "a whole number >= 0", "'" + parser.value(seed_opt).toStdString() + "'");
  }
  if (parser.isSet(threads_opt)) t.pso.threads = parseCount("--threads", parser.value(threads_opt));
  if (parser.isSet(objective_opt))
    t.tuning.objective = objectiveNamed(parser.value(objective_opt).toStdString(), "--objective").name;
  if (parser.isSet(effort_opt)) t.tuning.effort_weight = parseNonNegative("--effort-weight", parser.value(effort_opt));
  if (parser.isSet(mask_opt)) t.tuning.mask = parseGainMask(parser.value(mask_opt).toStdString());
  if (parser.isSet(bounds_opt)) parseGainBounds(parser.value(bounds_opt).toStdString(), t.tuning.bounds);
  if (parser.isSet(stall_opt)) t.pso.stall_iterations = parseCount("--stall", parser.value(stall_opt));
  if (parser.isSet(optimizer_opt))
    t.optimiser = optimiserNamed(parser.value(optimizer_opt).trimmed().toStdString(), "--optimizer").name;
  const OptimiserType& optimiser_type = optimiserNamed(t.optimiser, "--optimizer");
  for (const QString& item : parser.values(optimizer_option_opt)) {
    const int eq = item.indexOf('=');
    if (optimiser_type.options.empty())
      throwInvalid("--optimizer-option", "--optimizer other than pso with it (pso has its own flags)", "'" + item.toStdString() + "'");
    if (eq <= 0) throwInvalid("--optimizer-option", "KEY=VALUE", "'" + item.toStdString() + "'");
    const std::string key = item.left(eq).trimmed().toStdString();
    const double value = parseNumber("--optimizer-option " + key, item.mid(eq + 1));
    if (const auto it = t.optimiser_options.find(key); it != t.optimiser_options.end())
      throwInvalid("--optimizer-option " + key, "each option once",
                   "it twice (" + formatNumber(it->second) + " and " + formatNumber(value) + ")");
    t.optimiser_options[key] = value;
    validateOptions(optimiser_type.options, t.optimiser_options, "--optimizer-option", " ");
  }
  if (!optimiser_type.uses_pso_options)
    for (const auto* opt : {&preset_opt, &particles_opt, &iterations_opt, &c1_opt, &c2_opt, &inertia_opt, &stall_opt, &clamp_opt})
      if (parser.isSet(*opt))
        throwInvalid("--" + opt->names().front().toStdString(), "--optimizer pso with it (a PSO setting)",
                     "--optimizer " + t.optimiser);
  if (parser.isSet(polish_opt))
    t.polish.method = polishMethodNamed(parser.value(polish_opt).trimmed().toStdString(), "--polish").name;
  if (parser.isSet(polish_share_opt)) t.polish.share = parseNonNegative("--polish-share", parser.value(polish_share_opt));
  if (parser.isSet(polish_step_opt)) t.polish.initial_step = parsePositive("--polish-step", parser.value(polish_step_opt));
  for (const auto* opt : {&polish_share_opt, &polish_step_opt})
    if (parser.isSet(*opt) && !t.polish.on())
      throwInvalid("--" + opt->names().front().toStdString(), "--polish with it", "no --polish");
  // The registry's checks (ranges, the budget against the members, the polish), named as flags.
  try {
    validateOptimiserChoice(t);
  } catch (const std::invalid_argument& e) {
    std::string m = e.what();
    for (const auto& [from, to] : {std::pair<std::string, std::string>{"optimiser_options.", "--optimizer-option "},
                                   {t.optimiser + ".", "--optimizer-option "},
                                   {"optimiser_options:", "--optimizer-option:"},
                                   {"polish_share:", "--polish-share:"},
                                   {"polish_step:", "--polish-step:"},
                                   {"polish:", "--polish:"}})
      if (m.rfind(from, 0) == 0) {
        m = to + m.substr(from.size());
        break;
      }
    throw std::invalid_argument(m);
  }
  t.joint = parser.isSet(joint_opt);
  if (parser.isSet(robust_opt)) parseRobust(parser.value(robust_opt).toStdString(), "--robust", t.tuning.robust);
  if (parser.isSet(samples_opt)) {
    t.tuning.robust.samples = parseCount("--samples", parser.value(samples_opt), kMaxRobustSamples);
    if (!t.tuning.robust.on()) throwInvalid("--samples", "--robust with it", "no --robust");
  }
  if (parser.isSet(validation_opt)) {
    cl.validation_samples = parseCount("--validation-samples", parser.value(validation_opt), kMaxSamples);
    if (!t.tuning.robust.on()) throwInvalid("--validation-samples", "--robust with it", "no --robust");
  }
  if (parser.isSet(monte_carlo_opt)) cl.monte_carlo = parseCount("--monte-carlo", parser.value(monte_carlo_opt), kMaxSamples);
  for (const auto* opt : {&preset_opt, &particles_opt, &iterations_opt, &c1_opt, &c2_opt, &inertia_opt, &clamp_opt, &seed_opt,
                          &objective_opt, &effort_opt, &mask_opt, &bounds_opt, &stall_opt, &joint_opt,
                          &robust_opt, &optimizer_opt, &optimizer_option_opt, &polish_opt})
    if (!cl.tune && parser.isSet(*opt))
      throwInvalid("--" + opt->names().front().toStdString(), "--tune with it", "no --tune");
  // The Monte Carlo runs on worker threads too; elsewhere --threads would do nothing.
  if (parser.isSet(threads_opt) && !cl.tune && !cl.monte_carlo)
    throwInvalid("--threads", "--tune or --monte-carlo with it", "neither");
  // The uncertainty is sampled only by a Monte Carlo run or robust tuning: elsewhere it would be ignored.
  if (cl.headless && !cl.monte_carlo && !t.tuning.robust.on())
    for (const auto* opt : {&uncertainty_opt, &uncertain_opt, &sampling_opt})
      if (parser.isSet(*opt))
        throwInvalid("--" + opt->names().front().toStdString(),
                     "--monte-carlo or --robust with it (only they sample the uncertainty)", "neither");
  if (parser.isSet(compare_opt)) {
    for (const QString& item : parser.value(compare_opt).split(',', Qt::SkipEmptyParts)) {
      const std::string name = item.trimmed().toStdString();
      if (!registry.findController(name))
        throwInvalid("--compare", "controllers among " + registry.controllerNames(), "'" + name + "'");
      if (std::find(cl.compare.begin(), cl.compare.end(), name) != cl.compare.end())
        throwInvalid("--compare", "each controller once", "'" + name + "' twice");
      cl.compare.push_back(name);
    }
    if (cl.compare.size() < 2)
      throwInvalid("--compare", "at least two controllers, e.g. paper-pid,fopid", "'" + parser.value(compare_opt).toStdString() + "'");
    if (parser.isSet(controller_opt)) throwInvalid("--compare", "no --controller with it", "--controller");
    if (t.joint) throwInvalid("--compare", "no --joint with it", "--joint");
    if (cl.monte_carlo) throwInvalid("--compare", "no --monte-carlo with it", "--monte-carlo");
    if (t.tuning.robust.on()) throwInvalid("--compare", "no --robust with it", "--robust");
  }
  FigureRequest& f = cl.figures;
  f.enabled = !parser.isSet(no_figures_opt);
  if (parser.isSet(format_opt)) {
    f.formats.clear();
    for (const QString& item : parser.value(format_opt).split(',', Qt::SkipEmptyParts)) {
      const std::string name = item.trimmed().toLower().toStdString();
      if (name != "png" && name != "svg" && name != "pdf")
        throwInvalid("--format", "a list of png, svg, pdf", "'" + item.trimmed().toStdString() + "'");
      if (std::find(f.formats.begin(), f.formats.end(), name) == f.formats.end()) f.formats.push_back(name);
    }
    if (f.formats.empty()) throwInvalid("--format", "a list of png, svg, pdf", "''");
  }
  if (parser.isSet(size_opt)) {
    const QStringList parts = parser.value(size_opt).toLower().split('x');
    bool ok_w = false, ok_h = false;
    const int w = parts.size() == 2 ? parts[0].trimmed().toInt(&ok_w) : 0;
    const int h = parts.size() == 2 ? parts[1].trimmed().toInt(&ok_h) : 0;
    if (!ok_w || !ok_h || w < 100 || h < 100 || w > 8000 || h > 8000)
      throwInvalid("--size", "WIDTHxHEIGHT in pixels, each 100 to 8000", "'" + parser.value(size_opt).toStdString() + "'");
    f.width_px = w;
    f.height_px = h;
  }
  if (parser.isSet(dpi_opt)) {
    bool ok = false;
    const int dpi = parser.value(dpi_opt).trimmed().toInt(&ok);
    if (!ok || dpi < 30 || dpi > 1200) throwInvalid("--dpi", "a whole number from 30 to 1200", "'" + parser.value(dpi_opt).toStdString() + "'");
    f.dpi = dpi;
  }
  if (parser.isSet(frames_opt)) {
    f.frames = parseCount("--frames", parser.value(frames_opt));
    // Every frame is rendered into memory before the report is written: bound them, and their pixels.
    const double pixels = static_cast<double>(f.frames) * f.width_px * f.height_px;
    if (f.frames > kMaxFrames || pixels > kMaxFramePixels)
      throwInvalid("--frames", "at most " + std::to_string(kMaxFrames) + " frames and 1e9 pixels in all (frames x --size)",
                   "'" + parser.value(frames_opt).toStdString() + "' at " + std::to_string(f.width_px) + "x" +
                       std::to_string(f.height_px));
  }
  cl.session = parser.value(session_opt).toStdString();
  cl.screenshot = parser.value(screenshot_opt).toStdString();
  if (!cl.headless && !cl.help && !cl.version && !cl.list_scenarios) {
    // The window takes one scenario or a session; everything else is the headless report's.
    for (const auto* opt : {&tune_opt, &out_opt, &format_opt, &size_opt, &dpi_opt, &frames_opt, &no_figures_opt,
                            &compare_opt, &set_opt, &plant_opt, &controller_opt, &gains_opt, &duration_opt, &period_opt,
                            &step_opt, &integrator_opt, &uncertainty_opt, &uncertain_opt, &sampling_opt, &monte_carlo_opt,
                            &robust_opt, &samples_opt, &validation_opt})
      if (parser.isSet(*opt))
        throwInvalid("--" + opt->names().front().toStdString(), "--headless with it (the window sets it in its panels)",
                     "no --headless");
    if (cl.scenarios.size() > 1 || (cl.scenarios.size() == 1 && cl.scenarios.front() == "paper"))
      throwInvalid("--scenario", "one case or file for the window (several need --headless)",
                   "'" + parser.values(scenario_opt).join(",").toStdString() + "'");
    if (!cl.session.empty() && !cl.scenarios.empty())
      throwInvalid("--session-file", "no --scenario with it (the session holds its scenario)", "--scenario");
  } else {
    for (const auto* opt : {&session_opt, &screenshot_opt})
      if (parser.isSet(*opt) && cl.headless)
        throwInvalid("--" + opt->names().front().toStdString(), "the window (no --headless)", "--headless");
  }
  if (parser.isSet(out_opt)) {
    cl.out_dir = parser.value(out_opt).toStdString();
    if (cl.out_dir.empty()) throwInvalid("--out", "a folder", "''");
  }
  return cl;
}

}  // namespace wmr
