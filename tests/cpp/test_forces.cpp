// Forces: Newton's third law, the block sweep against a naive loop over the bonds (eq 8), and
// the restraint spring (restraint_law.hpp) against its definition.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "dlsm/calibration.hpp"
#include "dlsm/model.hpp"
#include "parameters_for_tests.hpp"

using namespace dlsm;

TEST(Forces, ObeyNewtonsThirdLaw) {
  auto L = cubic_lattice(0.005, 0.005, 0.005, 0.001);
  jitter(L, 0.2, 1);
  const auto k = calibrate(1e5, 0.2, L.alpha(), Formulation::ThreeD);
  Model m(L, testing_::elastic(k.k_n, k.k_s, 1000), Restraints{}, {});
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

TEST(Forces, BlockSweepMatchesANaiveLoopOverEveryBond) {
  // 20^3 particles: two sweep blocks, so the inner and the cross passes both run. An independent
  // loop over the bond list (paper eq 8, k_s = 0) must give the same forces up to rounding.
  auto L = cubic_lattice(0.02, 0.02, 0.02, 0.001);
  jitter(L, 0.1, 4);
  const auto p = testing_::elastic(calibrate(1e5, 0.25, L.alpha(), Formulation::ThreeD).k_n, 0.0, 1000);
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

TEST(Forces, RestraintSpringPullsTheMaskedComponentsBack) {
  // A restrained particle displaced by u: force -k u on the components in its mask, none on the
  // others; energy 1/2 k u^2 on those components.
  auto L = hexagonal_lattice(0.01, 0.01, 0.001, 0.004);
  Restraints r;
  const double k = 50.0;
  r.add(7, k, 1e9, 0b01);  // x only
  Model m(L, testing_::elastic(1e-9, 0.0, 1000), r, {});
  std::vector<double> f0[3], f[3];
  m.compute_forces(f0);
  m.position(0)[7] += 1e-4;
  m.position(1)[7] += 2e-4;
  m.compute_forces(f);
  // k_n = 1e-9: the bond springs' share is below the tolerance.
  EXPECT_NEAR(f[0][7] - f0[0][7], -k * 1e-4, 1e-9);
  EXPECT_NEAR(f[1][7] - f0[1][7], 0.0, 1e-9);
  EXPECT_NEAR(m.elastic_energy(), 0.5 * k * 1e-8, 1e-12);
}
