#include "scenario/registry.hpp"

#include <algorithm>
#include <stdexcept>

#include "common/value_check.hpp"
#include "control/computed_torque.hpp"
#include "control/fopid.hpp"
#include "control/kinematic.hpp"
#include "control/paper_pid.hpp"
#include "control/velocity_pid.hpp"
#include "trajectory/circle.hpp"
#include "trajectory/lemniscate.hpp"
#include "trajectory/line.hpp"
#include "trajectory/user_path.hpp"

namespace wmr {

Registry Registry::builtin() {
  Registry r;
  // Controllers: one line each; the first is the default.
  r.add(paperPidType());
  r.add(velocityPidType());
  r.add(computedTorqueType());
  r.add(kinematicType());
  r.add(fopidType());
  // Reference shapes: one line each; the first is the default.
  r.add(circleType());
  r.add(lemniscateType());
  r.add(lineType());
  // A user's own paths (docs/model.md §13).
  r.add(waypointsType());
  r.add(lapType());
  r.add(recordedType());
  return r;
}

namespace {

template <typename T>
void addEntry(std::vector<std::shared_ptr<const T>>& entries, T type, const char* what) {
  if (type.name.empty() || !type.make) throw std::logic_error(std::string("registry: a ") + what + " needs a name and a factory");
  if (std::any_of(entries.begin(), entries.end(), [&](const auto& e) { return e->name == type.name; }))
    throw std::logic_error(std::string("registry: the ") + what + " '" + type.name + "' is registered twice");
  entries.push_back(std::make_shared<const T>(std::move(type)));
}

template <typename T>
std::shared_ptr<const T> findEntry(const std::vector<std::shared_ptr<const T>>& entries, std::string_view name) {
  for (const auto& e : entries)
    if (e->name == name) return e;
  return nullptr;
}

}  // namespace

void Registry::add(ControllerType type) { addEntry(controllers_, std::move(type), "controller"); }
void Registry::add(TrajectoryType type) { addEntry(trajectories_, std::move(type), "trajectory type"); }
void Registry::add(PlantEffectType type) {
  // File keys, so that --set plant.NAME.KEY can name them.
  if (!isFileKey(type.name)) throw std::logic_error("registry: a plant effect's name '" + type.name + "' is not letters, digits and '_'");
  for (const NumberField& f : type.fields)
    if (!isFileKey(f.key)) throw std::logic_error("registry: the plant effect '" + type.name + "' has a field key '" + f.key + "' that is not letters, digits and '_'");
  if (!type.realistic.empty()) {
    // Each a value its field takes, so that the Realistic button never makes a plant the run refuses.
    if (type.realistic.size() != type.fields.size())
      throw std::logic_error("registry: the plant effect '" + type.name + "' has " + std::to_string(type.realistic.size()) +
                             " realistic values for " + std::to_string(type.fields.size()) + " fields");
    for (std::size_t i = 0; i < type.fields.size(); ++i) try {
        requireRule("plant." + type.name + "." + type.fields[i].key, type.fields[i].rule, type.realistic[i]);
      } catch (const std::invalid_argument& e) {
        throw std::logic_error(std::string("registry: a realistic value its field refuses: ") + e.what());
      }
  }
  const auto& parts = builtinPlantParts();
  if (type.name == "seed" || std::find(parts.begin(), parts.end(), type.name) != parts.end())
    throw std::logic_error("registry: '" + type.name + "' is a built-in part of a plant, not a module effect's name");
  addEntry(plant_effects_, std::move(type), "plant effect");
}

std::shared_ptr<const PlantEffectType> Registry::findPlantEffect(std::string_view name) const {
  return findEntry(plant_effects_, name);
}

const std::vector<std::string>& builtinPlantParts() {
  static const std::vector<std::string> parts{"robot", "friction", "disturbance", "actuator", "sensing"};
  return parts;
}

std::shared_ptr<const ControllerType> Registry::findController(std::string_view name) const {
  return findEntry(controllers_, name);
}

std::shared_ptr<const ControllerType> Registry::controller(std::string_view name, std::string_view field) const {
  if (auto found = findController(name)) return found;
  throwInvalid(field, "one of " + controllerNames(" "), "'" + std::string(name) + "'");
}

std::shared_ptr<const TrajectoryType> Registry::trajectory(std::string_view name, std::string_view field) const {
  if (auto found = findEntry(trajectories_, name)) return found;
  std::vector<std::string> names;
  for (const auto& t : trajectories_) names.push_back(t->name);
  throwInvalid(field, alternatives(names), "\"" + std::string(name) + "\"");
}

std::string Registry::controllerNames(std::string_view separator) const {
  std::string out;
  for (const auto& c : controllers_) {
    if (!out.empty()) out += separator;
    out += c->name;
  }
  return out;
}

const Registry& builtinRegistry() {
  static const Registry registry = Registry::builtin();  // immutable after this thread-safe initialisation
  return registry;
}

std::unique_ptr<Controller> makeController(std::string_view name, const Gains& gains, const RobotDynamics& model,
                                           const FractionalParams& fractional) {
  return builtinRegistry().controller(name)->make({gains, fractional}, model);
}

}  // namespace wmr
