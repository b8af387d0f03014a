#include "scenario/recorded_case.hpp"

#include <filesystem>

#include "scenario/parameter_paths.hpp"

namespace wmr {

RecordedCase recordedCase(const Scenario& from, std::vector<PathPoint> samples, const std::string& file_name,
                          const Registry& registry) {
  RecordedCase out{from, {}};
  Scenario& s = out.scenario;
  if (s.trajectory.typeName() != "recorded") s.trajectory = TrajectorySpec::defaults(registry.trajectory("recorded"));
  s.trajectory.points = std::move(samples);
  // Validated and fitted: throws for bad points or a path no spline follows.
  const std::shared_ptr<const Trajectory> reference = s.trajectory.shared();
  s.simulation.duration_s = s.trajectory.points.back().t - s.trajectory.points.front().t;
  const ReferenceSample start = reference->at(0.0);
  s.initial = {start.x, start.y, start.theta, 0.0, 0.0};
  s.name = std::filesystem::path(file_name).stem().string();
  s.description = "The recorded path " + file_name + ".";
  s.paper_mse.reset();
  s.target_mse.reset();
  if (s.uncertainty) {
    auto& p = s.uncertainty->parameters;
    for (auto it = p.begin(); it != p.end();) {
      // The start moved to the recording's first sample: a start setting drawn around absolute
      // values would draw around the old one.
      const Distribution& d = it->distribution;
      const bool absolute_start =
          it->key.rfind("initial.", 0) == 0 && (d.kind == Distribution::Kind::Uniform || d.mean.has_value());
      const std::optional<ScenarioParameter> parameter = findParameter(s, it->key);
      if (parameter && parameter->info.sampled && !absolute_start) {
        ++it;
      } else {
        out.dropped.push_back(it->key);
        it = p.erase(it);
      }
    }
    if (p.empty()) s.uncertainty.reset();
  }
  s.validate();
  return out;
}

}  // namespace wmr
