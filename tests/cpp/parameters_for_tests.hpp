// Complete ModelParameters for the tests: the engine has no defaults, so each test starts from
// an elastic model with every value set and switches on what it tests.
#pragma once
#include "dlsm/parameters.hpp"

namespace dlsm::testing_ {

/// Springs only (k_s = 0 skips the shear law), no damping, dt = 0.5 x the stability limit,
/// one step of drying phase, no relaxation, no hold.
inline ModelParameters elastic(double k_n, double k_s, double density) {
  ModelParameters p;
  p.k_n = k_n;
  p.k_s = k_s;
  p.density = density;
  p.damping = 0.0;
  p.dt = 0.0;
  p.dt_safety = 0.5;
  p.water_bonds = false;
  p.spring_failure = false;
  p.drying_steps = 1;
  p.relax_steps = 0;
  p.hold_duration = 0.0;
  return p;
}

}  // namespace dlsm::testing_
