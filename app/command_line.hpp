#pragma once
// The command line of wmr-tuner, parsed by QCommandLineParser into plain settings.

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <QStringList>

#include "control/controller_type.hpp"
#include "control/gains.hpp"
#include "io/scenario_io.hpp"
#include "optim/pso.hpp"
#include "sim/simulation_settings.hpp"
#include "tuning/tuning_request.hpp"

namespace wmr {

/// Overrides given on the command line; unset ones keep each scenario's value.
struct RunOverrides {
  std::vector<ScenarioSetting> settings;              ///< --set, in order, applied first
  std::shared_ptr<const ControllerType> controller;  ///< --controller, looked up in the registry
  std::vector<std::pair<std::size_t, double>> gains;  ///< (index in ControllerParams, value)
  std::optional<double> duration_s;
  std::optional<double> sample_period_s;
  std::optional<double> step_s;
  std::optional<Integrator> integrator;
};


/// Figures of the headless mode.
struct FigureRequest {
  bool enabled = true;
  std::vector<std::string> formats{"png"};  ///< png, svg, pdf
  int width_px = 1200, height_px = 800;
  int dpi = 150;
  std::size_t frames = 0;
};

struct CommandLine {
  bool headless = false;
  bool list_scenarios = false;
  bool help = false;
  bool version = false;
  std::vector<std::string> scenarios;  ///< as given; empty means "paper"
  std::vector<std::string> compare;    ///< --compare: controllers, the first compared with the others
  RunOverrides overrides;
  bool tune = false;    ///< --tune
  TuningRequest tuning;  ///< its options (--preset, --particles, …, --joint)
  FigureRequest figures;
  std::size_t monte_carlo = 0;            ///< --monte-carlo N: samples per case (0: none)
  std::size_t validation_samples = 1000;  ///< --validation-samples: the fresh population of --robust
  std::string out_dir = "out";
  std::string session;     ///< --session-file: a session file to open in the window
  std::string screenshot;  ///< --screenshot: save the window as PNG after the first run, then exit
  std::string help_text;
};

/// Parses the arguments (the first is the program). Throws std::invalid_argument with one
/// line naming the flag and value for an unknown flag or a malformed value.
CommandLine parseCommandLine(const QStringList& arguments);

/// "Kp=1,Ki=0.5" → (index, value) pairs; throws naming --gains and the bad piece.
std::vector<std::pair<std::size_t, double>> parseGainList(const std::string& text);
/// "Kp,k1" → the tuning mask; throws naming --tune-gains.
ParameterMask parseGainMask(const std::string& text);
/// "k1=0.1:20,Kp=0:5" applied onto bounds; throws naming --bounds.
void parseGainBounds(const std::string& text, GainBounds& bounds);

}  // namespace wmr
