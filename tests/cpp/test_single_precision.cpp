// The float32 step (ModelParameters.precision = float32, single_step.cpp) against independent
// truths: the harmonic pair's closed form, the float64 law under homogeneous strain (patch test),
// the same bits for any thread count and any split of advance(), and the refusal of what it does
// not run.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "cracking_drying.hpp"
#include "dlsm/calibration.hpp"
#include "dlsm/errors.hpp"
#include "dlsm/model.hpp"

using namespace dlsm;

namespace {

ModelParameters in_float32(ModelParameters p) {
  p.precision = Precision::float32;
  return p;
}

/// The drying, cracking block of test_gather_sweep.cpp in float32, restrained on every third
/// particle.
Model single_block(const Lattice& L, bool shear) {
  const ModelParameters p = in_float32(testing_::cracking_drying(L, shear, 400));
  Restraints r;
  for (std::size_t q = 0; q < L.n_particles(); q += 3) r.add(static_cast<int>(q), 200.0, 1.0, 3);
  return Model(L, p, r, testing_::cracking_weak_bonds(L));
}

/// x = x0 + E (x0 - centre) for a symmetric strain E (2D: xx, yy, xy; 3D: xx, yy, zz, xy, xz, yz).
void strain_homogeneously(Model& m, const double* E) {
  const int D = m.dim();
  double Em[3][3] = {};
  if (D == 2) { Em[0][0] = E[0]; Em[1][1] = E[1]; Em[0][1] = Em[1][0] = E[2]; }
  else {
    Em[0][0] = E[0]; Em[1][1] = E[1]; Em[2][2] = E[2];
    Em[0][1] = Em[1][0] = E[3]; Em[0][2] = Em[2][0] = E[4]; Em[1][2] = Em[2][1] = E[5];
  }
  double centre[3] = {};
  const std::size_t n = m.n_particles();
  for (int c = 0; c < D; ++c) {
    for (double x : m.reference_position(c)) centre[c] += x;
    centre[c] /= double(n);
  }
  for (std::size_t i = 0; i < n; ++i)
    for (int a = 0; a < D; ++a) {
      double u = 0.0;
      for (int b = 0; b < D; ++b) u += Em[a][b] * (m.reference_position(b)[i] - centre[b]);
      m.position(a)[i] = m.reference_position(a)[i] + u;
    }
}

/// Patch test: under a homogeneous strain the float32 forces are the float64 forces to 1e-5 of a
/// bond's force k_n |E| d, on every particle.
void expect_float64_forces(const Lattice& L, double nu, Formulation form) {
  const auto k = calibrate(1e5, nu, L.alpha(), form);
  ModelParameters p = testing_::elastic(k.k_n, k.k_s, 1936.0);
  Model m64(L, p, Restraints{}, {}), m32(L, in_float32(p), Restraints{}, {});
  ASSERT_TRUE(m32.single_precision());
  ASSERT_FALSE(m64.single_precision());
  const double E[6] = {1.0e-3, -4.0e-4, 2.5e-4, 3.0e-4, -2.0e-4, 1.5e-4};
  strain_homogeneously(m64, E);
  strain_homogeneously(m32, E);
  std::vector<double> f64[3], f32[3];
  m64.compute_forces(f64);
  m32.compute_forces(f32);
  const double scale = k.k_n * 1.0e-3 * L.spacing;
  double worst = 0.0, largest = 0.0;
  for (int c = 0; c < L.dim; ++c)
    for (std::size_t i = 0; i < L.n_particles(); ++i) {
      worst = std::max(worst, std::abs(f32[c][i] - f64[c][i]));
      largest = std::max(largest, std::abs(f64[c][i]));
    }
  EXPECT_GT(largest, 0.5 * scale);  // the boundary carries the strain: a real test
  EXPECT_LT(worst, 1e-5 * scale);
}

/// Two particles 1 mm apart along x joined by one spring (as in test_integrator.cpp).
Lattice spring_pair() {
  Lattice L;
  L.dim = 2;
  L.spacing = 1e-3;
  L.volume = 2e-9;
  L.x0[0] = {0.0, 1e-3};
  L.x0[1] = {0.0, 0.0};
  L.bond_i = {0};
  L.bond_j = {1};
  return L;
}

}  // namespace

TEST(SinglePrecision, CentralDifferencesFollowTheHarmonicPair) {
  // As Integrator.CentralDifferencesFollowTheHarmonicPair, in float32: u_n = u0 cos((n + 1/2)
  // theta) / cos(theta / 2), cos theta = 1 - (omega dt)^2 / 2.
  const Lattice L = spring_pair();
  auto p = in_float32(testing_::elastic(100.0, 0.0, 1000.0));
  p.dt_safety = 0.3;
  Model m(L, p, Restraints{}, {});
  const double u0 = 1e-7, wdt = std::sqrt(2 * 100.0 / m.particle_mass()) * m.dt();
  const double theta = std::acos(1.0 - 0.5 * wdt * wdt);
  m.position(0)[1] += u0;
  for (int n = 1; n <= 40; ++n) {
    m.advance(1);
    const double u = m.position(0)[1] - m.position(0)[0] - 1e-3;
    ASSERT_NEAR(u / u0, std::cos((n + 0.5) * theta) / std::cos(0.5 * theta), 1e-5) << "step " << n;
  }
}

TEST(SinglePrecision, CompensatedSumKeepsIncrementsBelowHalfAnUlp) {
  // A particle at u = 1e-4 m moving 3e-13 m a step, below half a float32 ulp of u (3.6e-12 m):
  // plain float32 would never move it. The spring is too soft to matter (k_n = 1e-30 N/m).
  const Lattice L = spring_pair();
  auto p = in_float32(testing_::elastic(1e-30, 0.0, 1000.0));
  p.dt = 1e-6;
  Model m(L, p, Restraints{}, {});
  ASSERT_TRUE(m.single_precision());
  m.position(0)[1] += 1e-4;
  m.velocity(0)[1] = 3e-13 / 1e-6;
  const double u0 = m.position(0)[1] - m.reference_position(0)[1];
  const float step = float(m.dt()) * float(m.velocity(0)[1]);  // the step's own increment
  m.advance(400);
  m.advance(600);  // the compensation carries over between calls
  const double u = m.position(0)[1] - m.reference_position(0)[1];
  const double exact = u0 + 1000.0 * double(step);
  EXPECT_GT(u - u0, 0.99 * 1000.0 * double(step));  // it moved
  EXPECT_LT(std::abs(u - exact), 1e-15);  // a float32 ulp of u is 7.3e-12 m
}

TEST(SinglePrecision, PatchTestGivesTheDoubleForcesIn2D) {
  auto L = hexagonal_lattice(0.03, 0.026, 0.001, 0.004);
  jitter(L, 0.2, 5);
  expect_float64_forces(L, 0.3, Formulation::PlaneStress);
}

TEST(SinglePrecision, PatchTestGivesTheDoubleForcesIn3D) {
  auto L = cubic_lattice(0.012, 0.012, 0.008, 0.001);
  jitter(L, 0.2, 5);
  expect_float64_forces(L, 0.2, Formulation::ThreeD);
}

TEST(SinglePrecision, StepsBitwiseEqualForAnyThreadCountAndAnySplitOfAdvance) {
  for (bool shear : {false, true}) {
    auto L = hexagonal_lattice(0.3, 0.07, 0.001, 0.004);  // six sweep blocks
    jitter(L, 0.2, 3);
    Model a = single_block(L, shear), b = single_block(L, shear);
    a.set_threads(1);
    a.advance(300);
    for (int threads : {2, 3, 1, 2}) {  // b changes its thread count every 75 steps
      b.set_threads(threads);
      b.advance(75);
    }
    ASSERT_GT(a.events().size(), 0u) << "shear " << shear;
    ASSERT_EQ(a.events().size(), b.events().size());
    for (std::size_t e = 0; e < a.events().size(); ++e) {
      EXPECT_EQ(a.events()[e].bond, b.events()[e].bond);
      EXPECT_EQ(a.events()[e].step, b.events()[e].step);
    }
    for (int c = 0; c < 2; ++c) {
      EXPECT_EQ(a.position(c), b.position(c));
      EXPECT_EQ(a.velocity(c), b.velocity(c));
    }
  }
}

TEST(SinglePrecision, StateMovedFromOutsideIsTakenUp) {
  // advance() keeps its float32 state between calls; a position changed in between is read.
  auto L = hexagonal_lattice(0.02, 0.02, 0.001, 0.004);
  Model m = single_block(L, true), ref = single_block(L, true);
  m.advance(10);
  ref.advance(10);
  m.position(0)[7] += 1e-5;
  m.advance(1);
  ref.advance(1);
  EXPECT_NE(m.position(0)[7], ref.position(0)[7]);
  EXPECT_NE(m.position(0)[8], ref.position(0)[8]);  // its neighbour felt it
}

TEST(SinglePrecision, SofteningIsRefusedNamingBothParameters) {
  auto L = hexagonal_lattice(0.02, 0.02, 0.001, 0.004);
  ModelParameters p = in_float32(testing_::cracking_drying(L, true, 400));
  p.failure_law = FailureLaw::softening;
  p.softening_strain = 0.004;
  try {
    Model m(L, p, Restraints{}, {});
    FAIL() << "float32 with the softening law was accepted";
  } catch (const InvalidParameter& e) {
    const std::string msg = e.what();
    EXPECT_NE(msg.find("ModelParameters.failure_law"), std::string::npos) << msg;
    EXPECT_NE(msg.find("ModelParameters.precision = float64"), std::string::npos) << msg;
  }
}
