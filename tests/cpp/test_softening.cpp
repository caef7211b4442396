// The softening failure law (FailureLaw::softening, bond_law.hpp): the force curve of one bond
// along a loading path with unloading, reloading and full opening; its dissipated energy; and
// the crack-band softening strain of calibration.hpp.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "dlsm/calibration.hpp"
#include "dlsm/model.hpp"
#include "parameters_for_tests.hpp"

using namespace dlsm;

namespace {

constexpr double kL0 = 1e-3, kKn = 100.0, kEpsT = 0.002, kEpsF = 0.01;

/// Two particles on x, one bond of length l0, the softening law.
Model pair() {
  Lattice L;
  L.dim = 2;
  L.spacing = kL0;
  L.volume = 2e-9;
  L.x0[0] = {0.0, kL0};
  L.x0[1] = {0.0, 0.0};
  L.bond_i = {0};
  L.bond_j = {1};
  auto p = testing_::elastic(kKn, 0.0, 1000.0);
  p.spring_failure = true;
  p.failure_strain = kEpsT;
  p.failure_law = FailureLaw::softening;
  p.softening_strain = kEpsF;
  return Model(L, p, Restraints{}, {});
}

/// The bond's tension at elongation u (the force on particle 0 along +x), then one step at
/// that elongation (the step records the history), the particles put back at rest.
double tension_then_step(Model& m, double u) {
  m.position(0)[0] = 0.0;
  m.position(0)[1] = kL0 + u;
  std::vector<double> f[3];
  m.compute_forces(f);
  m.advance(1);
  m.position(0)[0] = 0.0;
  m.position(0)[1] = kL0 + u;
  m.velocity(0)[0] = m.velocity(0)[1] = 0.0;
  return f[0][0];
}

}  // namespace

TEST(Softening, ForceCurveLoadsSoftensUnloadsOnTheSecantAndNeverRegains) {
  Model m = pair();
  ASSERT_FALSE(m.gather_sweep_on());  // the softening law runs the scatter sweep
  EXPECT_EQ(m.laws(), "normal+softening");
  const double us = kEpsT * kL0, uf = kEpsF * kL0, Fs = kKn * us;
  const auto env = [&](double u) {
    return u <= us ? kKn * u : u >= uf ? 0.0 : Fs * (uf - u) / (uf - us);
  };
  const double tol = 1e-9 * Fs;
  // Elastic loading to u*, then softening to u1 = (u* + u_f) / 2.
  for (double u : {0.25 * us, 0.5 * us, 0.99 * us}) EXPECT_NEAR(tension_then_step(m, u), kKn * u, tol) << u;
  EXPECT_EQ(m.dissipated_energy(), 0.0);
  const double u1 = 0.5 * (us + uf);
  for (double u : {1.2 * us, 0.5 * (us + u1), u1})
    EXPECT_NEAR(tension_then_step(m, u), env(u), tol) << u;
  EXPECT_NEAR(m.max_elongation()[0], u1, 1e-15);
  // Dissipated: (F* u_f / 2) (u_m - u*) / (u_f - u*), the area between the path and the secant.
  EXPECT_NEAR(m.dissipated_energy(), 0.5 * Fs * uf * (u1 - us) / (uf - us), 1e-12 * Fs * uf);
  // Unloading and reloading on the secant env(u1) / u1 (below u*, too), no regain of strength.
  const double secant = env(u1) / u1;
  for (double u : {0.8 * u1, 0.5 * us, 0.0, 0.3 * u1, u1})
    EXPECT_NEAR(tension_then_step(m, u), secant * u, tol) << u;
  EXPECT_NEAR(m.dissipated_energy(), 0.5 * Fs * uf * (u1 - us) / (uf - us), 1e-12 * Fs * uf);
  // In compression the damaged spring has k_n (crack faces in contact).
  EXPECT_NEAR(tension_then_step(m, -0.5 * us), -0.5 * Fs, tol);
  // Further loading follows the envelope down; at u_f the spring breaks.
  EXPECT_NEAR(tension_then_step(m, 0.9 * uf), env(0.9 * uf), tol);
  EXPECT_TRUE(m.events().empty());
  EXPECT_NEAR(tension_then_step(m, 1.1 * uf), 0.0, tol);
  ASSERT_EQ(m.events().size(), 1u);
  EXPECT_EQ(m.events()[0].kind, EventKind::spring_failure);
  EXPECT_EQ(m.count_broken_springs(), 1u);
  EXPECT_NEAR(m.dissipated_energy(), 0.5 * Fs * uf, 1e-12 * Fs * uf);  // the whole envelope
  // Broken: no tension ever again, contact in compression.
  EXPECT_EQ(tension_then_step(m, 0.5 * us), 0.0);
  EXPECT_NEAR(tension_then_step(m, -0.5 * us), -0.5 * Fs, tol);
  EXPECT_NEAR(m.dissipated_energy(), 0.5 * Fs * uf, 1e-12 * Fs * uf);
}

TEST(Softening, ElasticEnergyOfADamagedSpringIsOnItsSecant) {
  Model m = pair();
  const double us = kEpsT * kL0, uf = kEpsF * kL0, u1 = 0.5 * (us + uf);
  tension_then_step(m, u1);
  const double F1 = kKn * us * (uf - u1) / (uf - us);
  tension_then_step(m, 0.5 * u1);
  EXPECT_NEAR(m.elastic_energy(), 0.5 * (F1 / u1) * (0.5 * u1) * (0.5 * u1), 1e-9 * F1 * u1);
}

TEST(Softening, StrainFromFractureEnergyPerLattice) {
  // G_f = S k_n eps_t eps_f / 2 with S = 4 d / (sqrt 3 h) (2D) and S = 9 (3D).
  const double d = 1e-3, h = 4e-3, kn = 50.0, eps_t = 0.01, Gf = 0.3;
  const double e2 = fracture_softening_strain(2, d, h, kn, eps_t, Gf);
  EXPECT_NEAR(0.5 * (4.0 * d / (std::sqrt(3.0) * h)) * kn * eps_t * e2, Gf, 1e-12 * Gf);
  const double e3 = fracture_softening_strain(3, d, 0.0, kn, eps_t, Gf);
  EXPECT_NEAR(0.5 * 9.0 * kn * eps_t * e3, Gf, 1e-12 * Gf);
  EXPECT_THROW(fracture_softening_strain(2, d, h, kn, eps_t, -1.0), InvalidParameter);
}
