// Lattice geometry: neighbour counts, isotropic bond fabric, seeded jitter and weak-bond draws.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "dlsm/bond_network.hpp"
#include "dlsm/errors.hpp"
#include "dlsm/lattice.hpp"

using namespace dlsm;

namespace {
// Fabric moments of one particle's half-bonds: sum l^2 n_x^4 and sum l^2 n_x^2 n_y^2.
void fabric(const Lattice& L, int p, double& xxxx, double& xxyy) {
  xxxx = xxyy = 0.0;
  for (std::size_t b = 0; b < L.n_bonds(); ++b) {
    if (L.bond_i[b] != p && L.bond_j[b] != p) continue;
    double X[3] = {0, 0, 0}, r2 = 0;
    for (int c = 0; c < L.dim; ++c) {
      X[c] = L.x0[c][L.bond_j[b]] - L.x0[c][L.bond_i[b]];
      r2 += X[c] * X[c];
    }
    xxxx += X[0] * X[0] * X[0] * X[0] / r2;  // l^2 n_x^4
    xxyy += X[0] * X[0] * X[1] * X[1] / r2;
  }
}
}  // namespace

TEST(Lattice, CubicInteriorHasEighteenNeighboursAndIsotropicFabric) {
  const auto L = cubic_lattice(0.005, 0.005, 0.005, 0.001);
  ASSERT_EQ(L.n_particles(), 125u);
  EXPECT_EQ(L.n_bonds(), 3u * 5 * 5 * 4 + 6u * 5 * 4 * 4);
  const int centre = 62;  // (2, 2, 2)
  double a, b;
  fabric(L, centre, a, b);
  EXPECT_NEAR(a, 3.0 * b, 1e-18);  // DESIGN 3.1: sum l^2 n_x^4 = 3 sum l^2 n_x^2 n_y^2
  int deg = 0;
  for (std::size_t k = 0; k < L.n_bonds(); ++k) deg += (L.bond_i[k] == centre) + (L.bond_j[k] == centre);
  EXPECT_EQ(deg, 18);
}

TEST(Lattice, HexagonalInteriorHasSixNeighboursAtDistanceD) {
  const double d = 0.001;
  const auto L = hexagonal_lattice(0.01, 0.01, d, 0.004);
  const auto l = L.rest_lengths();
  for (double v : l) EXPECT_NEAR(v, d, 1e-15);
  const int p = L.n[0] * (L.n[1] / 2) + L.n[0] / 2;
  int deg = 0;
  for (std::size_t k = 0; k < L.n_bonds(); ++k) deg += (L.bond_i[k] == p) + (L.bond_j[k] == p);
  EXPECT_EQ(deg, 6);
  double a, b;
  fabric(L, p, a, b);
  EXPECT_NEAR(a, 3.0 * b, 1e-18);  // hexagonal fabric is isotropic too
  EXPECT_NEAR(L.volume, L.extent[0] * L.extent[1] * 0.004, 1e-18);
}

TEST(Lattice, BondsAreSortedWithSmallerIndexFirst) {
  const auto L = cubic_lattice(0.004, 0.003, 0.003, 0.001);
  for (std::size_t b = 0; b < L.n_bonds(); ++b) {
    EXPECT_LT(L.bond_i[b], L.bond_j[b]);
    if (b) EXPECT_TRUE(L.bond_i[b - 1] < L.bond_i[b] ||
                       (L.bond_i[b - 1] == L.bond_i[b] && L.bond_j[b - 1] < L.bond_j[b]));
  }
}

TEST(Lattice, JitterIsSeededAndBounded) {
  auto a = hexagonal_lattice(0.01, 0.01, 0.001, 0.004), b = a, c = a;
  const auto ref = a;
  jitter(a, 0.3, 42);
  jitter(b, 0.3, 42);
  jitter(c, 0.3, 43);
  EXPECT_EQ(a.x0[0], b.x0[0]);
  EXPECT_NE(a.x0[0], c.x0[0]);
  for (std::size_t p = 0; p < a.n_particles(); ++p)
    EXPECT_LE(std::abs(a.x0[0][p] - ref.x0[0][p]), 0.15 * 0.001 + 1e-18);
}

TEST(BondNetwork, WeakBondDrawHasTheRequestedCountAndIsSeeded) {
  const auto w = choose_weak_bonds(1000, 0.1, 7);
  EXPECT_EQ(w.size(), 100u);
  EXPECT_EQ(w, choose_weak_bonds(1000, 0.1, 7));
  EXPECT_NE(w, choose_weak_bonds(1000, 0.1, 8));
  EXPECT_EQ(choose_weak_bonds(1000, 0.0, 7).size(), 0u);
  EXPECT_EQ(choose_weak_bonds(1000, 1.0, 7).size(), 1000u);
}

TEST(BondNetwork, CsrListsEveryBondTwice) {
  const auto L = cubic_lattice(0.004, 0.004, 0.004, 0.001);
  const BondNetwork bn(L, true);
  EXPECT_EQ(bn.row.back(), static_cast<int>(2 * bn.size()));
  std::vector<int> seen(bn.size(), 0);
  for (int k = 0; k < bn.row.back(); ++k) ++seen[bn.bond[k]];
  for (int s : seen) EXPECT_EQ(s, 2);
}

TEST(BondNetwork, SplitSeparatesBondsThatLeaveTheirSweepBlock) {
  // 20^3 particles: several sweep blocks, so some bonds cross a block end.
  const auto L = cubic_lattice(0.02, 0.02, 0.02, 0.001);
  const BondNetwork bn(L, false);
  ASSERT_GT(bn.n_blocks(), 1);
  std::size_t crossing = 0;
  for (std::size_t p = 0; p < bn.n_particles(); ++p) {
    const std::int64_t end = std::min<std::int64_t>(bn.n_particles(), (p / bn.block + 1) * std::int64_t(bn.block));
    ASSERT_LE(bn.up[p], bn.split[p]);
    ASSERT_LE(bn.split[p], bn.up[p + 1]);
    for (int b = bn.up[p]; b < bn.up[p + 1]; ++b) EXPECT_EQ(bn.j[b] >= end, b >= bn.split[p]);
    crossing += bn.up[p + 1] - bn.split[p];
  }
  EXPECT_GT(crossing, 0u);
}

TEST(BondNetwork, RefusesBondsOfOneParticleOutOfOrder) {
  auto L = cubic_lattice(0.003, 0.002, 0.002, 0.001);
  std::swap(L.bond_j[0], L.bond_j[1]);  // both belong to particle 0
  ASSERT_EQ(L.bond_i[0], L.bond_i[1]);
  try {
    BondNetwork bn(L, false);
    FAIL() << "bonds out of order were accepted";
  } catch (const InvalidParameter& e) {
    EXPECT_NE(std::string(e.what()).find("sorted by j"), std::string::npos) << e.what();
  }
}
