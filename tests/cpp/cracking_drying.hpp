// The drying, cracking test scene of test_gather_sweep.cpp and build_fingerprint.cpp: strong
// drying with water bonds, 30 % weak bonds and spring failure, so that a few hundred steps
// crack most of the lattice.
#pragma once
#include <cstdint>
#include <vector>

#include "dlsm/calibration.hpp"
#include "dlsm/model.hpp"
#include "parameters_for_tests.hpp"

namespace dlsm::testing_ {

/// shear = false: k_s = 0 (nu = 1/4 in 3D, 1/3 in 2D plane stress); true: the DLSM shear spring
/// (nu = 0.2 in 3D, 0.3 in 2D plane stress, as the paper's scenes). Drying lasts drying_steps.
inline ModelParameters cracking_drying(const Lattice& L, bool shear, std::int64_t drying_steps) {
  const auto k = L.dim == 3 ? calibrate(1e5, shear ? 0.2 : 0.25, L.alpha(), Formulation::ThreeD)
                            : calibrate(1e5, shear ? 0.3 : 1.0 / 3.0, L.alpha(), Formulation::PlaneStress);
  ModelParameters p = elastic(k.k_n, k.k_s, 1936.0);
  p.damping = 10.0;
  p.water_bonds = true;
  p.air_entry_strain = 0.02;
  p.weak_factor = 0.3;
  p.spring_failure = true;
  p.failure_strain = 0.002;
  p.failure_law = FailureLaw::brittle;
  p.drying.a = exponent_from_volumetric_strain(0.145);
  p.drying.w0 = 0.319;
  p.drying.w_final = 0.22;
  p.drying_steps = drying_steps;
  return p;
}

/// Its weak water bonds (30 %, seed 11).
inline std::vector<std::int32_t> cracking_weak_bonds(const Lattice& L) {
  return choose_weak_bonds(L.n_bonds(), 0.3, 11);
}

}  // namespace dlsm::testing_
