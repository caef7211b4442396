// Local strain: the vector lanes give the bits of the scalar sum; homogeneous strain is exact.
#include <gtest/gtest.h>

#include <cmath>

#include "dlsm/lattice.hpp"
#include "dlsm/local_strain.hpp"

using namespace dlsm;

namespace {

/// eps of particle p written out from its definition (DESIGN 3.3): H = sum over intact bonds in
/// row order of (u_j - u_p) X^T, G = H A_p^-1, eps = sym(G); the operations in the engine's order.
std::vector<double> strain_by_definition(int D, const std::vector<double>* x0,
                                         const std::vector<double>* x, const BondNetwork& bn,
                                         const std::vector<double>& a_inv) {
  const int S = sym_size(D), n = static_cast<int>(x0[0].size());
  std::vector<double> eps(static_cast<std::size_t>(n) * S);
  for (int p = 0; p < n; ++p) {
    double H[3][3] = {}, A[3][3], G[3][3] = {};
    for (int k = bn.row[p]; k < bn.row[p + 1]; ++k) {
      if (!(bn.state[bn.bond[k]] & kSpringIntact)) continue;
      const int j = bn.nbr[k];
      double X[3], du[3];
      for (int c = 0; c < D; ++c) {
        X[c] = x0[c][j] - x0[c][p];
        du[c] = (x[c][j] - x[c][p]) - X[c];
      }
      for (int a = 0; a < D; ++a)
        for (int b = 0; b < D; ++b) H[a][b] += du[a] * X[b];
    }
    const double* ai = &a_inv[static_cast<std::size_t>(p) * S];
    const int off[3][3] = {{0, 3, 4}, {3, 1, 5}, {4, 5, 2}};  // 3D (xx, yy, zz, xy, xz, yz)
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) A[a][b] = D == 2 ? ai[a == b ? a : 2] : ai[off[a][b]];
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b)
        for (int c = 0; c < D; ++c) G[a][b] += H[a][c] * A[c][b];
    double* e = &eps[static_cast<std::size_t>(p) * S];
    if (D == 2) {
      e[0] = G[0][0]; e[1] = G[1][1]; e[2] = 0.5 * (G[0][1] + G[1][0]);
    } else {
      e[0] = G[0][0]; e[1] = G[1][1]; e[2] = G[2][2];
      e[3] = 0.5 * (G[0][1] + G[1][0]);
      e[4] = 0.5 * (G[0][2] + G[2][0]);
      e[5] = 0.5 * (G[1][2] + G[2][1]);
    }
  }
  return eps;
}

void expect_equal_to_definition(const LocalStrainOperator& op, const Lattice& L,
                                const std::vector<double>* x, const BondNetwork& bn) {
  const auto want = strain_by_definition(L.dim, L.x0, x, bn, op.inverse());
  for (int threads : {1, 2}) {
    std::vector<double> eps;
    op.compute(x, bn, eps, threads);
    ASSERT_EQ(eps.size(), want.size());
    for (std::size_t k = 0; k < eps.size(); ++k)
      ASSERT_EQ(eps[k], want[k]) << "strain component " << k % sym_size(L.dim) << " of particle "
                                 << k / sym_size(L.dim) << ", " << threads << " threads";
  }
}

void expect_vector_lanes_match_definition(Lattice L) {
  jitter(L, 0.2, 11);
  BondNetwork bn(L, false);
  LocalStrainOperator op(L.dim, L.x0, bn);
  std::vector<double> x[3];
  SeededStream rng(3);
  for (int c = 0; c < L.dim; ++c) {
    x[c] = L.x0[c];
    for (double& v : x[c]) v += 1e-5 * (rng.uniform() - 0.5);
  }
  // Intact: most of the lattice runs as vector lanes, its boundary one by one.
  const std::size_t n = L.n_particles(), vec_intact = op.vector_particles();
  EXPECT_GT(vec_intact, n / 2);
  EXPECT_LT(vec_intact, n);
  expect_equal_to_definition(op, L, x, bn);
  // A crack in the first quarter of the particles (every 3rd bond there breaks; the operator is
  // told about both ends): its items leave the vector path, the rest keep it.
  for (std::size_t b = 0; b < bn.size(); b += 3)
    if (static_cast<std::size_t>(bn.i[b]) < n / 4) {
      bn.state[b] &= ~kSpringIntact;
      op.update_particle(bn.i[b], bn);
      op.update_particle(bn.j[b], bn);
    }
  EXPECT_LT(op.vector_particles(), vec_intact);
  EXPECT_GT(op.vector_particles(), vec_intact / 3);
  expect_equal_to_definition(op, L, x, bn);
}

}  // namespace

TEST(LocalStrain, VectorLanesGiveTheBitsOfTheDefinitionOnACubicLattice) {
  expect_vector_lanes_match_definition(cubic_lattice(0.012, 0.011, 0.01, 0.001));
}

TEST(LocalStrain, VectorLanesGiveTheBitsOfTheDefinitionOnAHexagonalLattice) {
  expect_vector_lanes_match_definition(hexagonal_lattice(0.03, 0.02, 0.001, 0.004));
}

TEST(LocalStrain, HomogeneousStrainIsRecoveredOnEveryPath) {
  // u = E x0 with a symmetric E: the least-squares strain is E exactly (up to rounding) at every
  // particle whose neighbourhood spans the space, vector lanes and scalar ones alike.
  auto L = cubic_lattice(0.01, 0.009, 0.008, 0.001);
  jitter(L, 0.2, 2);
  BondNetwork bn(L, false);
  LocalStrainOperator op(3, L.x0, bn);
  const double E[3][3] = {{1e-3, 2e-4, -3e-4}, {2e-4, -5e-4, 1e-4}, {-3e-4, 1e-4, 7e-4}};
  std::vector<double> x[3];
  for (int c = 0; c < 3; ++c) {
    x[c] = L.x0[c];
    for (std::size_t p = 0; p < L.n_particles(); ++p)
      for (int k = 0; k < 3; ++k) x[c][p] += E[c][k] * L.x0[k][p];
  }
  std::vector<double> eps;
  op.compute(x, bn, eps, 2);
  const double want[6] = {E[0][0], E[1][1], E[2][2], E[0][1], E[0][2], E[1][2]};
  ASSERT_EQ(op.degenerate_count(), 0u);
  for (std::size_t p = 0; p < L.n_particles(); ++p)
    for (int s = 0; s < 6; ++s) ASSERT_NEAR(eps[p * 6 + s], want[s], 1e-13) << "particle " << p;
}
