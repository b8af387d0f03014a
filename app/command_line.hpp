#pragma once
// The command line of wmr-tuner, parsed by QCommandLineParser into plain settings.

#include <optional>
#include <string>
#include <vector>

#include <QStringList>

#include "control/gains.hpp"
#include "sim/simulation_settings.hpp"

namespace wmr {

/// Overrides given on the command line; unset ones keep each scenario's value.
struct RunOverrides {
  std::optional<std::string> controller;
  std::vector<std::pair<std::size_t, double>> gains;  ///< (index in Gains, value)
  std::optional<double> duration_s;
  std::optional<double> sample_period_s;
  std::optional<double> step_s;
  std::optional<Integrator> integrator;
};

struct CommandLine {
  bool headless = false;
  bool list_scenarios = false;
  bool help = false;
  bool version = false;
  std::vector<std::string> scenarios;  ///< as given; empty means "paper"
  RunOverrides overrides;
  std::string out_dir = "out";
  std::string help_text;
};

/// Parses the arguments (the first is the program). Throws std::invalid_argument with one
/// line naming the flag and value for an unknown flag or a malformed value.
CommandLine parseCommandLine(const QStringList& arguments);

/// "Kp=1,Ki=0.5" → (index, value) pairs; throws naming --gains and the bad piece.
std::vector<std::pair<std::size_t, double>> parseGainList(const std::string& text);

}  // namespace wmr
