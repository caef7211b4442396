// The explicit step (eq 4): a free harmonic pair, degenerate neighbourhoods, and the same bits
// for any thread count.
#include <gtest/gtest.h>

#include <cmath>

#include "dlsm/calibration.hpp"
#include "dlsm/model.hpp"
#include "parameters_for_tests.hpp"

using namespace dlsm;

namespace {
/// A drying, cracking model with every particle restrained (slip capacity 0.5 N).
Model drying_model(const Lattice& L, double nu, bool shear = true) {
  const auto k = calibrate(1e5, nu, L.alpha(), L.dim == 3 ? Formulation::ThreeD : Formulation::PlaneStress);
  ModelParameters p = testing_::elastic(k.k_n, shear ? k.k_s : 0.0, 1936.0);
  p.damping = 10.0;
  p.water_bonds = true;
  p.air_entry_strain = 0.04;
  p.weak_factor = 0.5;
  p.spring_failure = true;
  p.failure_strain = 0.005;
  p.failure_law = FailureLaw::brittle;
  p.drying.a = exponent_from_volumetric_strain(0.145);
  p.drying.w0 = 0.319;
  p.drying.w_final = 0.22;
  p.drying_steps = 2000;
  Restraints r;
  for (std::size_t q = 0; q < L.n_particles(); ++q) r.add(static_cast<int>(q), 50.0, 0.5, 3);
  return Model(L, p, r, choose_weak_bonds(L.n_bonds(), 0.2, 3));
}
}  // namespace

TEST(Integrator, CentralDifferencesFollowTheHarmonicPair) {
  // Two particles, one spring, stretched by u0 and released from rest (v at -dt/2 = 0). Eq 4 is
  // u_{n+1} - 2 u_n + u_{n-1} = -(omega dt)^2 u_n with omega^2 = 2 k / m and u_{-1} = u_0, so
  // u_n = u0 cos((n + 1/2) theta) / cos(theta / 2), cos theta = 1 - (omega dt)^2 / 2.
  Lattice L;
  L.dim = 2;
  L.spacing = 1e-3;
  L.volume = 2e-9;
  L.x0[0] = {0.0, 1e-3};
  L.x0[1] = {0.0, 0.0};
  L.bond_i = {0};
  L.bond_j = {1};
  auto p = testing_::elastic(100.0, 0.0, 1000.0);
  p.dt_safety = 0.3;
  Model m(L, p, Restraints{}, {});
  const double u0 = 1e-7, wdt = std::sqrt(2 * 100.0 / m.particle_mass()) * m.dt();
  const double theta = std::acos(1.0 - 0.5 * wdt * wdt);
  m.position(0)[1] += u0;
  for (int n = 1; n <= 40; ++n) {
    m.advance(1);
    const double u = m.position(0)[1] - m.position(0)[0] - 1e-3;
    ASSERT_NEAR(u / u0, std::cos((n + 0.5) * theta) / std::cos(0.5 * theta), 1e-6) << "step " << n;
  }
}

TEST(Integrator, ColinearNeighbourhoodGivesNoNaN) {
  const auto L = cubic_lattice(0.01, 0.001, 0.001, 0.001);  // a single row: A_i is singular
  auto m = drying_model(L, 0.2);
  m.advance(50);
  for (double v : m.position(0)) EXPECT_TRUE(std::isfinite(v));
  // A singular A_i gives a zero local strain, so the shear springs exert no force: the row moves
  // as it does without them (k_s = 0).
  auto central = drying_model(L, 0.2, /*shear=*/false);
  central.advance(50);
  for (int c = 0; c < 3; ++c)
    for (std::size_t i = 0; i < L.n_particles(); ++i)
      EXPECT_NEAR(m.position(c)[i], central.position(c)[i], 1e-15) << "axis " << c << " particle " << i;
  EXPECT_GT(std::abs(m.position(0)[L.n_particles() - 1] - L.x0[0][L.n_particles() - 1]), 1e-9);
}

TEST(Integrator, BitwiseIdenticalForOneAndTwoThreads) {
  auto L = hexagonal_lattice(0.1, 0.06, 0.001, 0.004);  // > 4096 particles: work is split
  jitter(L, 0.2, 5);
  auto a = drying_model(L, 0.2), b = drying_model(L, 0.2);
  a.set_threads(1);
  b.set_threads(2);
  a.advance(2200);
  b.advance(2200);
  ASSERT_GT(a.events().size(), 0u);
  EXPECT_EQ(a.events().size(), b.events().size());
  for (int c = 0; c < 2; ++c) EXPECT_EQ(a.position(c), b.position(c));
  EXPECT_EQ(a.kinetic_energy(), b.kinetic_energy());
}
