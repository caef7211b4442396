// Model: Newton's third law, degenerate neighbourhoods, stable step, determinism across threads.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dlsm/calibration.hpp"
#include "dlsm/errors.hpp"
#include "dlsm/model.hpp"

using namespace dlsm;

namespace {
Model make(const Lattice& L, double nu, bool water) {
  ModelParameters p;
  const auto k = calibrate(1e5, nu, L.alpha(), L.dim == 3 ? Formulation::ThreeD : Formulation::PlaneStress);
  p.k_n = k.k_n;
  p.k_s = k.k_s;
  p.density = 1936.0;
  p.damping = 10.0;
  if (water) {
    p.water_bonds = true;
    p.air_entry_strain = 0.04;
    p.weak_factor = 0.5;
    p.spring_failure = true;
    p.failure_strain = 0.005;
    p.drying.a = exponent_from_volumetric_strain(0.145);
    p.drying.w0 = 0.319;
    p.drying.w_final = 0.22;
    p.drying_steps = 2000;
  }
  Restraints r;
  for (std::size_t q = 0; q < L.n_particles(); ++q) r.add(static_cast<int>(q), 50.0, 0.5, 3);
  return Model(L, p, r, choose_weak_bonds(L.n_bonds(), 0.2, 3));
}
}  // namespace

TEST(Model, ForcesObeyNewtonsThirdLaw) {
  auto L = cubic_lattice(0.005, 0.005, 0.005, 0.001);
  jitter(L, 0.2, 1);
  Model m(L, ModelParameters{[&] { ModelParameters p; auto k = calibrate(1e5, 0.2, L.alpha(), Formulation::ThreeD); p.k_n = k.k_n; p.k_s = k.k_s; p.density = 1000; return p; }()},
          Restraints{}, {});
  SeededStream rng(9);
  for (int c = 0; c < 3; ++c)
    for (auto& x : m.position(c)) x += 1e-5 * (rng.uniform() - 0.5);
  std::vector<double> f[3];
  m.compute_forces(f);
  for (int c = 0; c < 3; ++c) {
    double s = 0, a = 0;
    for (double v : f[c]) { s += v; a += std::abs(v); }
    EXPECT_GT(a, 0.0);
    EXPECT_LT(std::abs(s), 1e-12 * a);
  }
}

TEST(Model, ColinearNeighbourhoodGivesNoNaN) {
  const auto L = cubic_lattice(0.01, 0.001, 0.001, 0.001);  // a single row: A_i is singular
  auto m = make(L, 0.2, true);
  m.advance(50);
  for (double v : m.position(0)) EXPECT_TRUE(std::isfinite(v));
}

TEST(Model, RefusesAStepAboveTheStabilityLimit) {
  const auto L = hexagonal_lattice(0.01, 0.01, 0.001, 0.004);
  ModelParameters p;
  const auto k = calibrate(1e5, 0.2, L.alpha(), Formulation::PlaneStress);
  p.k_n = k.k_n; p.k_s = k.k_s; p.density = 1936;
  const double limit = Model(L, p, Restraints{}, {}).stable_dt();
  p.dt = 1.1 * limit;
  EXPECT_THROW(Model(L, p, Restraints{}, {}), InvalidParameter);
  p.dt = 0.9 * limit;
  EXPECT_NO_THROW(Model(L, p, Restraints{}, {}));
}

TEST(Model, StableStepMatchesTheChainAnalyticLimit) {
  // A free chain of equal springs: omega_max -> 2 sqrt(k/m) as the chain grows.
  const auto L = cubic_lattice(0.2, 0.001, 0.001, 0.001);
  ModelParameters p;
  p.k_n = 100.0; p.density = 1000.0;
  const Model m(L, p, Restraints{}, {});
  const double mass = 1000.0 * 1e-9;
  EXPECT_NEAR(std::sqrt(m.omega_max_squared(2000)) / (2 * std::sqrt(p.k_n / mass)), 1.0, 2e-3);
}

TEST(Model, BitwiseIdenticalForOneAndTwoThreads) {
  auto L = hexagonal_lattice(0.1, 0.06, 0.001, 0.004);  // > 4096 particles: work is split
  jitter(L, 0.2, 5);
  auto a = make(L, 0.2, true), b = make(L, 0.2, true);
  a.set_threads(1);
  b.set_threads(2);
  a.advance(2200);
  b.advance(2200);
  ASSERT_GT(a.events().size(), 0u);
  EXPECT_EQ(a.events().size(), b.events().size());
  for (int c = 0; c < 2; ++c) EXPECT_EQ(a.position(c), b.position(c));
  EXPECT_EQ(a.kinetic_energy(), b.kinetic_energy());
}

TEST(Model, BlockSweepMatchesANaiveLoopOverEveryBond) {
  // 20^3 particles: two sweep blocks, so the inner and the cross passes both run. An independent
  // loop over the bond list (paper eq 8, k_s = 0) must give the same forces up to rounding.
  auto L = cubic_lattice(0.02, 0.02, 0.02, 0.001);
  jitter(L, 0.1, 4);
  ModelParameters p;
  p.k_n = calibrate(1e5, 0.25, L.alpha(), Formulation::ThreeD).k_n;
  p.density = 1000;
  Model m(L, p, Restraints{}, {});
  ASSERT_GT(m.bonds().n_blocks(), 1);
  SeededStream rng(5);
  for (int c = 0; c < 3; ++c)
    for (auto& x : m.position(c)) x += 1e-5 * (rng.uniform() - 0.5);
  const auto& bn = m.bonds();
  std::vector<double> naive[3];
  for (int c = 0; c < 3; ++c) naive[c].assign(m.n_particles(), 0.0);
  double fmax = 0.0;
  for (std::size_t b = 0; b < bn.size(); ++b) {
    const int i = bn.i[b], j = bn.j[b];
    double dx[3], r2 = 0.0;
    for (int c = 0; c < 3; ++c) { dx[c] = m.position(c)[j] - m.position(c)[i]; r2 += dx[c] * dx[c]; }
    const double r = std::sqrt(r2), F = p.k_n * (r - bn.l0[b]);
    for (int c = 0; c < 3; ++c) { naive[c][i] += F * dx[c] / r; naive[c][j] -= F * dx[c] / r; }
  }
  for (int c = 0; c < 3; ++c)
    for (double v : naive[c]) fmax = std::max(fmax, std::abs(v));
  ASSERT_GT(fmax, 0.0);
  for (int threads : {1, 2}) {
    m.set_threads(threads);
    std::vector<double> f[3];
    m.compute_forces(f);
    for (int c = 0; c < 3; ++c)
      for (std::size_t q = 0; q < m.n_particles(); ++q)
        ASSERT_NEAR(f[c][q], naive[c][q], 1e-9 * fmax) << "particle " << q << " component " << c;
  }
}
