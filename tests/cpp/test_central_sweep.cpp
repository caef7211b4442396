// Central-force sweep (k_s = 0: bond pass + particle gather) against the fixed-block scatter
// order it must reproduce bit for bit: every bond computed once from its lower end, +fb on i
// and -fb on j, first the bonds inside each block in bond order, then the bonds between blocks
// k and k + 1 (even k, then odd k). Checked on a cracked, drying 3D lattice of several blocks,
// with 1 and 2 threads.
#include <gtest/gtest.h>

#include <cmath>

#include "dlsm/calibration.hpp"
#include "dlsm/model.hpp"

using namespace dlsm;

namespace {

Model drying_block(const Lattice& L) {
  ModelParameters p;
  p.k_n = calibrate(1e5, 0.25, L.alpha(), Formulation::ThreeD).k_n;  // nu = 1/4: k_s = 0
  p.density = 1936.0;
  p.damping = 10.0;
  p.water_bonds = true;
  p.air_entry_strain = 0.02;
  p.weak_factor = 0.3;
  p.spring_failure = true;
  p.failure_strain = 0.002;
  p.drying.a = exponent_from_volumetric_strain(0.145);
  p.drying.w0 = 0.319;
  p.drying.w_final = 0.22;
  p.drying_steps = 400;
  Restraints r;
  for (std::size_t q = 0; q < L.n_particles(); ++q)
    if (L.x0[2][q] < 0.5e-3) r.add(static_cast<int>(q), 200.0, 1.0, 3);  // base
  return Model(L, p, r, choose_weak_bonds(L.n_bonds(), 0.3, 11));
}

/// The scatter sweep written out serially: the definition of the summation order.
void scatter_reference(const Model& m, std::vector<double>* f) {
  const BondNetwork& bn = m.bonds();
  const ModelParameters& p = m.parameters();
  const double eps_s = p.drying.shrinkage_strain(m.drying_time());
  const std::size_t n = m.n_particles();
  for (int c = 0; c < 3; ++c) f[c].assign(n, 0.0);
  auto& model = const_cast<Model&>(m);
  const auto bond = [&](std::size_t b) {
    const int i = bn.i[b], j = bn.j[b];
    double dx[3], r2 = 0.0;
    for (int c = 0; c < 3; ++c) {
      dx[c] = model.position(c)[j] - model.position(c)[i];
      r2 += dx[c] * dx[c];
    }
    const double r = std::sqrt(r2), L = bn.l0[b], un = r - L;
    const std::uint8_t s = bn.state[b];
    double F;
    if (s & kSpringIntact) {
      F = p.k_n * un;
      if (s & kWaterIntact) F += p.k_n * eps_s * L;  // eq 9a
    } else {
      F = un < 0.0 ? p.k_n * un : 0.0;
    }
    const double g = F / r;
    for (int c = 0; c < 3; ++c) {
      const double fb = g * dx[c];
      f[c][i] += fb;
      f[c][j] -= fb;
    }
  };
  const int B = bn.block, nb = bn.n_blocks();
  for (std::size_t b = 0; b < bn.size(); ++b)
    if (bn.i[b] / B == bn.j[b] / B) bond(b);  // inner bonds
  for (int parity : {0, 1})
    for (std::size_t b = 0; b < bn.size(); ++b)
      if (bn.i[b] / B != bn.j[b] / B && (bn.i[b] / B) % 2 == parity) bond(b);  // crosses
  ASSERT_GT(nb, 2);  // both kinds of cross occur
  const Restraints& rs = m.restraints();
  for (std::size_t r = 0; r < rs.size(); ++r) {
    const int q = rs.particle[r];
    for (int c = 0; c < 3; ++c)
      if (rs.mask[r] >> c & 1)
        f[c][q] -= rs.stiffness[r] * (model.position(c)[q] - m.reference_position(c)[q] - rs.anchor[c][r]);
  }
}

}  // namespace

TEST(CentralSweep, ReproducesTheScatterOrderBitwise) {
  auto L = cubic_lattice(0.03, 0.03, 0.016, 0.001);  // 30 x 30 x 16: four sweep blocks
  jitter(L, 0.2, 3);
  Model m = drying_block(L);
  m.advance(250);
  ASSERT_GT(m.count_broken_springs(), 0u);
  ASSERT_GT(m.count_failed_water_bonds(), 0u);
  std::vector<double> ref[3];
  scatter_reference(m, ref);
  for (int threads : {1, 2}) {
    m.set_threads(threads);
    std::vector<double> f[3];
    m.compute_forces(f);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(f[c], ref[c]) << "component " << c << ", " << threads << " threads";
  }
}

TEST(CentralSweep, StepsBitwiseEqualForOneAndTwoThreads) {
  auto L = cubic_lattice(0.03, 0.03, 0.016, 0.001);
  jitter(L, 0.2, 3);
  Model a = drying_block(L), b = drying_block(L);
  a.set_threads(1);
  b.set_threads(2);
  a.advance(300);
  b.advance(300);
  ASSERT_GT(a.events().size(), 0u);
  ASSERT_EQ(a.events().size(), b.events().size());
  for (std::size_t e = 0; e < a.events().size(); ++e) {
    EXPECT_EQ(a.events()[e].bond, b.events()[e].bond);
    EXPECT_EQ(a.events()[e].step, b.events()[e].step);
  }
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(a.position(c), b.position(c));
    EXPECT_EQ(a.velocity(c), b.velocity(c));
  }
}
