#pragma once
// Two plant effects as modules, for tests only (model/plant_effect.hpp): a drag on the body and a
// viscous friction at the wheels, and a registry with them (the built-in one plus one line each).

#include "scenario/registry.hpp"

namespace wmr::testing {

/// "test_drag": f_e = (−c_v v, −c_ω ω), fields linear_Nspm and angular_Nmsprad (default 0).
PlantEffectType dragEffectType();
/// "test_viscous": τ_e = −b φ̇ per wheel, field viscous_Nms (default 0): the built-in friction
/// with no Coulomb part, as a module.
PlantEffectType viscousEffectType();
/// The built-in registry with both.
const Registry& registryWithTestEffects();

}  // namespace wmr::testing
