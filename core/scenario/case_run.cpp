#include "scenario/case_run.hpp"

#include <algorithm>
#include <cmath>
#include <charconv>
#include <utility>

#include "common/demand.hpp"
#include "common/value_check.hpp"

namespace wmr {

namespace {
Scenario validated(Scenario scenario) {
  scenario.validate();
  return scenario;
}

/// One pass over the reference at the sample times of the whole duration, t_0 … t_N as the run
/// logs them (whether or not the run got there): its peaks |v_r|, |ω_r|, and where following it
/// alone needs a wheel rate (|v_r| + b |ω_r|)/r above the plant's no-load speed (docs/model.md §13).
void sweepReference(const Scenario& scenario, const Trajectory& reference, CaseRun& out) {
  const PlantSettings& plant = scenario.plant;
  const std::optional<double> limit = plant.actuator ? plant.actuator->no_load_speed_radps : std::nullopt;
  const RobotParams& robot = plant.robot ? *plant.robot : scenario.robot;  // the simulated robot's wheels
  const SimulationSettings& sim = scenario.simulation;
  for (std::size_t k = 0; k <= sim.sampleCount(); ++k) {
    const ReferenceSample r = reference.at(static_cast<double>(k) * sim.sample_period_s);
    out.reference_peak_v = std::max(out.reference_peak_v, std::abs(r.v));
    out.reference_peak_omega = std::max(out.reference_peak_omega, std::abs(r.omega));
    if (limit && (std::abs(r.v) + robot.half_track_m * std::abs(r.omega)) / robot.wheel_radius_m > *limit)
      out.reference_beyond_drive.emplace_back(r.x, r.y);
  }
}
}  // namespace

CaseAssembly::CaseAssembly(Scenario scenario)
    : scenario_(validated(std::move(scenario))), model_(scenario_.robot),
      plant_(scenario_.robot, scenario_.plant, scenario_.simulation.duration_s),
      trajectory_(scenario_.trajectory.shared()) {}

RunSummary CaseAssembly::run(const ControllerParams& params, RunLog* log, std::stop_token stop,
                              std::atomic<std::size_t>* samples_done) const {
  const Scenario& s = scenario_;
  const auto controller = s.controller->make(params, model_);
  const Simulator simulator(*trajectory_, *controller, s.simulation, plant_);
  return simulator.run(s.initial.toPlantState(), log, std::move(stop), samples_done);
}

CaseRun runCase(const Scenario& scenario, std::stop_token stop, std::atomic<std::size_t>* samples_done) {
  CaseRun result;
  result.scenario = scenario;
  const CaseAssembly assembly(scenario);
  result.summary = assembly.run(scenario.params(), &result.log, stop, samples_done);
  if (result.summary.cancelled) return result;  // never shown: the reference's sweeps are not owed
  sweepReference(assembly.scenario(), assembly.trajectory(), result);
  return result;
}

std::vector<RunRemark> runRemarks(const CaseRun& run) {
  std::vector<RunRemark> out;
  const RunSummary& s = run.summary;
  if (run.scenario.plant.actuator) {
    const double share = s.saturationFraction();
    const RemarkWeight weight = share >= 0.2 ? RemarkWeight::Severe : share >= 0.02 ? RemarkWeight::Warning : RemarkWeight::Note;
    // std::to_chars: a '.' whatever locale the process runs in (snprintf follows Qt's setlocale).
    char digits[32];
    const auto end = std::to_chars(digits, digits + sizeof digits, 100.0 * share, std::chars_format::fixed, share < 0.1 ? 1 : 0).ptr;
    const std::string percent = std::string(digits, end) + " %";
    out.push_back({"drives saturated " + percent + " of the time", weight, "saturated " + percent});
  }
  if (s.status != RunStatus::Ok) return out;  // a diverged run's peaks are the divergence's
  const auto peak = [&](const char* name, const char* unit, double value, double reference, double floor) {
    const double ratio = value / std::max(reference, floor);
    const RemarkWeight weight = ratio > 10.0 ? RemarkWeight::Severe : ratio > 3.0 ? RemarkWeight::Warning : RemarkWeight::Note;
    const std::string figure = std::string(name) + " " + formatSignificant(value) + " " + unit;
    std::string text = "peak " + figure, brief = figure;
    if (weight != RemarkWeight::Note) {
      text += reference > 0.0 ? " (" + formatSignificant(value / reference) + "× the reference's " + formatSignificant(reference) + ")"
                              : std::string(" (the reference's is 0)");
      if (reference > 0.0) brief += " (" + formatSignificant(value / reference) + "×)";
    }
    out.push_back({std::move(text), weight, std::move(brief)});
  };
  peak("|v|", "m/s", s.metrics.peak_v, run.reference_peak_v, 0.1);
  peak("|ω|", "rad/s", s.metrics.peak_omega, run.reference_peak_omega, 1.0);
  return out;
}

std::string statusName(RunStatus status) {
  switch (status) {
    case RunStatus::Ok: return "ok";
    case RunStatus::Diverged: return "diverged";
  }
  WMR_DEMAND(false);
  return {};
}

}  // namespace wmr
