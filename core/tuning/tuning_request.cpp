#include "tuning/tuning_request.hpp"

namespace wmr {

void TuningRequest::usePreset(PsoPreset p) {
  preset = p;
  const PsoOptions o = PsoOptions::preset(p);
  pso.c1 = o.c1;
  pso.c2 = o.c2;
  pso.inertia = o.inertia;
  pso.inertia_end = o.inertia_end;
  pso.constriction = o.constriction;
}

}  // namespace wmr
