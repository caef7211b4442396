// The stable step: omega_max of M^-1 K by power iteration against closed forms, and the
// refusal of a step above 2 / omega_max.
#include <gtest/gtest.h>

#include <cmath>

#include "dlsm/calibration.hpp"
#include "dlsm/errors.hpp"
#include "dlsm/model.hpp"
#include "parameters_for_tests.hpp"

using namespace dlsm;

namespace {
/// Two particles d apart along x, one bond, in a 2D model: mass = density x volume / 2.
Lattice two_particles(double d) {
  Lattice L;
  L.dim = 2;
  L.spacing = d;
  L.thickness = d;
  L.volume = 2 * d * d * d;
  L.x0[0] = {0.0, d};
  L.x0[1] = {0.0, 0.0};
  L.bond_i = {0};
  L.bond_j = {1};
  return L;
}
}  // namespace

TEST(StableStep, TwoParticlesGiveTheRelativeModeExactly) {
  // One spring k between two masses m: the modes are rigid (0) and relative, omega^2 = 2 k / m.
  const double d = 1e-3, k = 100.0, rho = 1000.0;
  const Model m(two_particles(d), testing_::elastic(k, 0.0, rho), Restraints{}, {});
  const double mass = rho * d * d * d;
  ASSERT_DOUBLE_EQ(m.particle_mass(), mass);
  EXPECT_NEAR(m.omega_max_squared() / (2 * k / mass), 1.0, 1e-6);
  // stable_dt keeps a 2 % margin on omega^2: 2 / sqrt(1.02 omega^2).
  EXPECT_NEAR(m.stable_dt() / (2.0 / std::sqrt(1.02 * 2 * k / mass)), 1.0, 1e-6);
  // dt = 0: dt_safety x the limit.
  EXPECT_DOUBLE_EQ(m.dt(), 0.5 * m.stable_dt());
}

TEST(StableStep, RestraintSpringsAddTheirStiffness) {
  // Both particles restrained along x with k_r: the relative mode has omega^2 = (2 k + k_r) / m.
  const double d = 1e-3, k = 100.0, kr = 60.0, rho = 1000.0;
  Restraints r;
  r.add(0, kr, INFINITY, 0b01);
  r.add(1, kr, INFINITY, 0b01);
  const Model m(two_particles(d), testing_::elastic(k, 0.0, rho), r, {});
  const double mass = rho * d * d * d;
  EXPECT_NEAR(m.omega_max_squared() / ((2 * k + kr) / mass), 1.0, 1e-6);
}

TEST(StableStep, MatchesTheFreeChainClosedForm) {
  // A free chain of N equal masses and springs: omega_j^2 = 4 k / m sin^2(j pi / 2N),
  // j = 0 .. N - 1, so omega_max^2 = 4 k / m sin^2((N - 1) pi / 2N).
  const auto L = cubic_lattice(0.2, 0.001, 0.001, 0.001);
  const int n = static_cast<int>(L.n_particles());
  const Model m(L, testing_::elastic(100.0, 0.0, 1000.0), Restraints{}, {});
  const double mass = 1000.0 * 1e-9, s = std::sin((n - 1) * M_PI / (2.0 * n));
  EXPECT_NEAR(m.omega_max_squared(2000) / (4 * 100.0 / mass * s * s), 1.0, 4e-3);
}

TEST(StableStep, RefusesAStepAboveTheLimit) {
  const auto L = hexagonal_lattice(0.01, 0.01, 0.001, 0.004);
  const auto k = calibrate(1e5, 0.2, L.alpha(), Formulation::PlaneStress);
  auto p = testing_::elastic(k.k_n, k.k_s, 1936);
  const double limit = Model(L, p, Restraints{}, {}).stable_dt();
  p.dt = 1.1 * limit;
  try {
    Model(L, p, Restraints{}, {});
    FAIL() << "a step above the limit was accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("ModelParameters.dt = "), std::string::npos) << e.what();
  }
  p.dt = 0.9 * limit;
  EXPECT_NO_THROW(Model(L, p, Restraints{}, {}));
}
