// Gather sweep (bond pass + particle gather) against the fixed-block scatter order it must
// reproduce bit for bit: every bond computed once from its lower end, +fb on i and -fb on j,
// first the bonds inside each block in bond order, then the bonds between blocks k and k + 1
// (even k, then odd k). Checked on cracked, drying 3D and 2D lattices of several blocks, without
// shear (k_s = 0) and with the DLSM shear spring, with 1, 2 and 3 threads, across thread
// changes, and where the scatter sweep stays (a lattice the gather plan does not fit), which
// must give the same bits too.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "cracking_drying.hpp"
#include "dlsm/calibration.hpp"
#include "dlsm/local_strain.hpp"
#include "dlsm/model.hpp"

using namespace dlsm;

namespace {

/// A drying, cracking block (cracking_drying.hpp), restrained at its base (3D) or on every
/// third particle (2D).
Model drying_block(const Lattice& L, bool shear = false, const Restraints* restraints = nullptr) {
  const ModelParameters p = testing_::cracking_drying(L, shear, 400);
  Restraints r;
  for (std::size_t q = 0; q < L.n_particles(); ++q)
    if (L.dim == 2 ? q % 3 == 0 : L.x0[2][q] < 0.5e-3)  // base (3D), every third particle (2D)
      r.add(static_cast<int>(q), 200.0, 1.0, 3);
  return Model(L, p, restraints ? *restraints : r, testing_::cracking_weak_bonds(L));
}

/// 30 x 30 x 16 jittered cubic lattice: four sweep blocks.
Lattice cube_of_four_blocks() {
  auto L = cubic_lattice(0.03, 0.03, 0.016, 0.001);
  jitter(L, 0.2, 3);
  return L;
}

/// 300 x 70 jittered hexagonal lattice: six sweep blocks.
Lattice strip_of_six_blocks() {
  auto L = hexagonal_lattice(0.3, 0.06, 0.001, 0.004);
  jitter(L, 0.2, 8);
  return L;
}

/// The scatter sweep written out serially: the definition of the summation order.
void scatter_reference(const Model& m, std::vector<double>* f, int min_blocks = 3) {
  const BondNetwork& bn = m.bonds();
  const ModelParameters& p = m.parameters();
  const double eps_s = *p.water_bonds ? p.drying.shrinkage_strain(m.drying_time()) : 0.0;
  const std::size_t n = m.n_particles();
  const int D = m.dim();
  for (int c = 0; c < 3; ++c) f[c].assign(c < D ? n : 0, 0.0);
  auto& model = const_cast<Model&>(m);
  // Local strains from a fresh operator on the current bond states (its own tests check it).
  std::vector<double> x0[3], eps;
  for (int c = 0; c < 3; ++c) x0[c] = m.reference_position(c);
  const int S = sym_size(D);
  if (p.k_s != 0.0) {
    std::vector<double> x[3];
    for (int c = 0; c < D; ++c) x[c] = model.position(c);
    LocalStrainOperator(D, x0, bn).compute(x, bn, eps, 1);
  }
  const auto bond = [&](std::size_t b) {
    const int i = bn.i[b], j = bn.j[b];
    double dx[3], r2 = 0.0;
    for (int c = 0; c < D; ++c) {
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
    double fb[3];
    for (int c = 0; c < D; ++c) fb[c] = g * dx[c];
    if (p.k_s != 0.0 && (s & kSpringIntact)) {
      // DLSM shear spring: u_s = eps_b X - (X . eps_b X / l0^2) X, eps_b = eps_i + eps_j (the
      // 1/2 in k_s), X = x0_j - x0_i.
      double e[6], X[3], t[3], xt = 0.0;
      for (int k = 0; k < S; ++k) e[k] = eps[i * S + k] + eps[j * S + k];
      for (int c = 0; c < D; ++c) X[c] = x0[c][j] - x0[c][i];
      if (D == 2) {
        t[0] = e[0] * X[0] + e[2] * X[1];
        t[1] = e[2] * X[0] + e[1] * X[1];
      } else {
        t[0] = e[0] * X[0] + e[3] * X[1] + e[4] * X[2];
        t[1] = e[3] * X[0] + e[1] * X[1] + e[5] * X[2];
        t[2] = e[4] * X[0] + e[5] * X[1] + e[2] * X[2];
      }
      for (int c = 0; c < D; ++c) xt += X[c] * t[c];
      const double sn = xt / (L * L);
      for (int c = 0; c < D; ++c) fb[c] += 0.5 * p.k_s * (t[c] - sn * X[c]);
    }
    for (int c = 0; c < D; ++c) {
      f[c][i] += fb[c];
      f[c][j] -= fb[c];
    }
  };
  const int B = bn.block, nb = bn.n_blocks();
  for (std::size_t b = 0; b < bn.size(); ++b)
    if (bn.i[b] / B == bn.j[b] / B) bond(b);  // inner bonds
  for (int parity : {0, 1})
    for (std::size_t b = 0; b < bn.size(); ++b)
      if (bn.i[b] / B != bn.j[b] / B && (bn.i[b] / B) % 2 == parity) bond(b);  // crosses
  ASSERT_GE(nb, min_blocks);  // with 3 or more, both kinds of cross occur
  const Restraints& rs = m.restraints();
  for (std::size_t r = 0; r < rs.size(); ++r) {
    const int q = rs.particle[r];
    for (int c = 0; c < D; ++c)
      if (rs.mask[r] >> c & 1)
        f[c][q] -= rs.stiffness[r] * (model.position(c)[q] - m.reference_position(c)[q] - rs.anchor[c][r]);
  }
}

}  // namespace

/// The engine's forces against scatter_reference, 1-3 threads.
static void expect_scatter_bits(Model& m) {
  std::vector<double> ref[3];
  scatter_reference(m, ref);
  for (int threads : {1, 2, 3}) {
    m.set_threads(threads);
    std::vector<double> f[3];
    m.compute_forces(f);
    for (int c = 0; c < m.dim(); ++c)
      EXPECT_EQ(f[c], ref[c]) << "component " << c << ", " << threads << " threads";
  }
}

/// Drying, cracking steps, then expect_scatter_bits.
static void expect_scatter_bits_after_cracking(const Lattice& L, bool shear = false,
                                               bool gather = true) {
  Model m = drying_block(L, shear);
  ASSERT_EQ(m.gather_sweep_on(), gather);
  ASSERT_EQ(m.parameters().k_s != 0.0, shear);
  m.advance(250);
  ASSERT_GT(m.count_broken_springs(), 0u);
  ASSERT_GT(m.count_failed_water_bonds(), 0u);
  expect_scatter_bits(m);
}

TEST(GatherSweep, ReproducesTheScatterOrderBitwise) {
  const Lattice L = cube_of_four_blocks();
  expect_scatter_bits_after_cracking(L);
}

TEST(GatherSweep, ReproducesTheScatterOrderBitwiseIn2D) {
  const Lattice L = strip_of_six_blocks();
  expect_scatter_bits_after_cracking(L);
}

TEST(GatherSweep, ReproducesTheScatterOrderBitwiseWithShearIn2D) {
  const Lattice L = strip_of_six_blocks();
  expect_scatter_bits_after_cracking(L, true);
}

TEST(GatherSweep, ReproducesTheScatterOrderBitwiseWithShearIn3D) {
  const Lattice L = cube_of_four_blocks();
  expect_scatter_bits_after_cracking(L, true);
}

TEST(GatherSweep, ShearIn3DKeepsTheScatterSweepWhereTheRingIsLarge) {
  // 70 x 70 x 8: each thread's ring of 3D shear forces would be 1.8 MB, above
  // Model::prepare_sweep's limit, so the scatter sweep runs, with the same bits.
  auto L = cubic_lattice(0.07, 0.07, 0.008, 0.001);
  jitter(L, 0.2, 4);
  expect_scatter_bits_after_cracking(L, true, false);
}

TEST(GatherSweep, KeepsTheScatterSweepWhereThePlanDoesNotFit) {
  // Particle 0 bonded to all 299 others: more bonds to higher-numbered particles than the
  // gather plan's slot bytes index.
  Lattice L;
  L.dim = 3;
  L.spacing = 1e-3;
  const int n = 300;
  for (int q = 0; q < n; ++q) {
    L.x0[0].push_back(q * 1e-3);
    L.x0[1].push_back((q % 7) * 1e-4);
    L.x0[2].push_back(0.0);
  }
  for (int q = 1; q < n; ++q) { L.bond_i.push_back(0); L.bond_j.push_back(q); }
  for (int q = 1; q + 1 < n; ++q) { L.bond_i.push_back(q); L.bond_j.push_back(q + 1); }
  L.volume = n * 1e-9;
  Model m(L, testing_::elastic(1e3, 0.0, 2000), Restraints{}, {});
  ASSERT_FALSE(m.gather_sweep_on());
  SeededStream rng(2);
  for (int c = 0; c < 2; ++c)
    for (auto& x : m.position(c)) x += 1e-5 * (rng.uniform() - 0.5);
  std::vector<double> ref[3], f[3];
  scatter_reference(m, ref, 1);
  m.compute_forces(f);
  for (int c = 0; c < 3; ++c) EXPECT_EQ(f[c], ref[c]);
  m.advance(20);
  for (double v : m.position(0)) EXPECT_TRUE(std::isfinite(v));
}

TEST(GatherPlan, OneRingRowPerBondOffset) {
  // Bonds with the same offset j - i share a ring row and bonds with different offsets do not,
  // so lanes of particles next to a surface read the same rows as their neighbours.
  const BondNetwork bn(cube_of_four_blocks(), true);
  const GatherPlan plan(bn);
  EXPECT_EQ(plan.ring_slots, 9);  // the 9 upper neighbours of the cubic lattice
  std::map<int, int> row_of_offset, offset_of_row;
  for (std::size_t b = 0; b < bn.size(); ++b) {
    const int off = bn.j[b] - bn.i[b], row = plan.ring_row[b];
    EXPECT_EQ(row_of_offset.emplace(off, row).first->second, row) << "bond " << b;
    EXPECT_EQ(offset_of_row.emplace(row, off).first->second, off) << "bond " << b;
  }
  for (std::size_t k = 0; k < bn.nbr.size(); ++k) ASSERT_EQ(plan.slot[k], plan.ring_row[bn.bond[k]]);
}

/// A chain of 9,000 particles (3 sweep blocks), each bonded to the next and to one 2 .. 291
/// places on (the same for runs of 8 particles, so four of them can share their offsets as
/// lanes): 291 distinct offsets, more than a slot byte indexes, but at most 2 bonds to
/// higher-numbered particles. 3D, or 2D (with the DLSM shear spring in the gather).
static Lattice chain_with_many_offsets(int dim) {
  Lattice L;
  L.dim = dim;
  L.spacing = 1e-3;
  const int n = 9000;
  SeededStream rng(5);
  for (int q = 0; q < n; ++q) {
    L.x0[0].push_back(q * 1e-3 + 2e-4 * (rng.uniform() - 0.5));
    L.x0[1].push_back(1e-3 * std::sin(0.37 * q));
    if (dim == 3) L.x0[2].push_back(0.0);
  }
  for (int q = 0; q + 1 < n; ++q) {
    L.bond_i.push_back(q);
    L.bond_j.push_back(q + 1);
    const int far = q + 2 + (q / 8) % 290;
    if (far < n) { L.bond_i.push_back(q); L.bond_j.push_back(far); }
  }
  if (dim == 2) L.thickness = 1e-3;
  L.volume = n * 1e-9;
  return L;
}

static void expect_scatter_bits_with_rows_by_place(int dim, bool shear) {
  Model m = drying_block(chain_with_many_offsets(dim), shear);
  const GatherPlan plan(m.bonds());
  ASSERT_EQ(plan.ring_slots, 2);  // rows by place, not by offset
  int two_bond_lanes = 0;  // lane groups whose second bond sits in row 1
  for (std::size_t i = 0; i + 1 < m.bonds().up.size(); ++i)
    two_bond_lanes += plan.up_lane[i] && m.bonds().up[i + 1] - m.bonds().up[i] == 2;
  ASSERT_GT(two_bond_lanes, 1000);
  SeededStream jolt(6);
  for (int c = 0; c < 2; ++c)
    for (auto& x : m.position(c)) x += 1e-6 * (jolt.uniform() - 0.5);
  m.advance(100);
  expect_scatter_bits(m);
}

TEST(GatherSweep, ReproducesTheScatterOrderWithRowsByPlaceWhereOffsetsAreMany) {
  expect_scatter_bits_with_rows_by_place(3, false);
}

TEST(GatherSweep, ReproducesTheScatterOrderWithRowsByPlaceWithShearIn2D) {
  expect_scatter_bits_with_rows_by_place(2, true);
}

/// Steps with 1 thread against a run that changes its thread count (2, 3, 1, 2).
static void expect_same_steps_for_any_thread_count(const Lattice& L, bool shear) {
  Model a = drying_block(L, shear), b = drying_block(L, shear);
  a.set_threads(1);
  a.advance(300);
  for (int threads : {2, 3, 1, 2}) {  // b changes its thread count every 75 steps
    b.set_threads(threads);
    b.advance(75);
  }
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

TEST(GatherSweep, StepsBitwiseEqualForAnyThreadCount) {
  const Lattice L = cube_of_four_blocks();
  expect_same_steps_for_any_thread_count(L, false);
}

TEST(GatherSweep, StepsBitwiseEqualForAnyThreadCountWithShearIn2D) {
  const Lattice L = strip_of_six_blocks();
  expect_same_steps_for_any_thread_count(L, true);
}

TEST(GatherSweep, StepsBitwiseEqualForAnyThreadCountWithShearIn3D) {
  const Lattice L = cube_of_four_blocks();
  expect_same_steps_for_any_thread_count(L, true);
}

/// A restraint on every particle, weak enough to slip, on both in-plane axes except for a band
/// of x only; added in particle order (four consecutive ones run as lanes) or in reverse
/// (never as lanes: their storage is not consecutive). Each spring acts on its own particle
/// alone, so both orders must give the same bits.
static void expect_restraint_lanes_give_the_scalar_bits(const Lattice& L, bool shear) {
  Restraints fwd, rev;
  const int n = static_cast<int>(L.n_particles());
  const auto mask = [&](int q) -> std::uint8_t { return q % 97 < 10 ? 1 : 3; };
  for (int q = 0; q < n; ++q) fwd.add(q, 200.0, 2e-3, mask(q));
  for (int q = n - 1; q >= 0; --q) rev.add(q, 200.0, 2e-3, mask(q));
  Model a = drying_block(L, shear, &fwd), b = drying_block(L, shear, &rev);
  a.set_threads(2);
  b.set_threads(2);
  a.advance(300);
  b.advance(300);
  int slipped = 0;
  for (int q = 0; q < n; ++q) slipped += a.restraints().anchor[0][q] != 0.0;
  ASSERT_GT(slipped, 0);
  ASSERT_LT(slipped, n);
  ASSERT_GT(a.events().size(), 0u);
  ASSERT_EQ(a.events().size(), b.events().size());
  for (int c = 0; c < 3; ++c) {
    EXPECT_EQ(a.position(c), b.position(c));
    EXPECT_EQ(a.velocity(c), b.velocity(c));
  }
}

TEST(GatherSweep, RestraintLanesGiveTheScalarBits) {
  expect_restraint_lanes_give_the_scalar_bits(cube_of_four_blocks(), false);
  expect_restraint_lanes_give_the_scalar_bits(strip_of_six_blocks(), true);
  expect_restraint_lanes_give_the_scalar_bits(cube_of_four_blocks(), true);
}
