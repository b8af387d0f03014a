#pragma once
// A scenario file's "plant" object (docs/model.md §10), read and written: io/scenario_io.hpp's
// reader and writer call these; the schema is in docs/file-formats.md.

#include <nlohmann/json.hpp>

#include "io/json_reader.hpp"
#include "model/plant_settings.hpp"
#include "model/robot_params.hpp"
#include "scenario/registry.hpp"

namespace wmr {

/// Strict (unknown keys are errors naming "plant.…"); a part left out is off, a key left out takes
/// its default, plant.robot's the nominal robot's. The registry's module effects are parts too
/// (plant.<name> with its fields), read in the registry's order.
PlantSettings readPlant(JsonObjectReader r, const RobotParams& nominal, const Registry& registry);
nlohmann::json plantJson(const PlantSettings& plant);
/// {"mass_kg", "inertia_c_kgm2", "half_track_m", "wheel_radius_m", "com_offset_m"}.
nlohmann::json robotJson(const RobotParams& robot);

}  // namespace wmr
