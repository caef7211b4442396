#include "dlsm/local_strain.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <cstdint>

namespace dlsm {

namespace {

constexpr double kMinConditioning = 0.2;

template <int D>
void invert_particle(int p, const std::vector<double>* x0, const BondNetwork& bn, double* out) {
  using Mat = Eigen::Matrix<double, D, D>;
  Mat A = Mat::Zero();
  for (int k = bn.row[p]; k < bn.row[p + 1]; ++k) {
    if (!(bn.state[bn.bond[k]] & kSpringIntact)) continue;
    Eigen::Matrix<double, D, 1> X;
    for (int c = 0; c < D; ++c) X[c] = x0[c][bn.nbr[k]] - x0[c][p];
    A += X * X.transpose();
  }
  Eigen::SelfAdjointEigenSolver<Mat> es(A);
  const auto ev = es.eigenvalues();
  const double lmax = ev.maxCoeff(), lmin = ev.minCoeff();
  constexpr int S = sym_size(D);
  // A neighbourhood that does not span the space, or spans it badly, gets no strain (never NaN).
  // Badly means lambda_min < kMinConditioning lambda_max: a near-colinear pair of bonds left by
  // cracking would otherwise amplify noise by lambda_max / lambda_min into the shear forces and
  // push omega_max past the step chosen at the start (found by tests/test_hard_cases.py). Intact
  // neighbourhoods pass: hexagonal interior 1, edge 0.6, corner 1/3; cubic faces, edges, corners.
  if (!(lmax > 0.0) || lmin < kMinConditioning * lmax) {
    for (int s = 0; s < S; ++s) out[s] = 0.0;
    return;
  }
  const Mat inv = es.eigenvectors() * ev.cwiseInverse().asDiagonal() * es.eigenvectors().transpose();
  if constexpr (D == 2) {
    out[0] = inv(0, 0); out[1] = inv(1, 1); out[2] = inv(0, 1);
  } else {
    out[0] = inv(0, 0); out[1] = inv(1, 1); out[2] = inv(2, 2);
    out[3] = inv(0, 1); out[4] = inv(0, 2); out[5] = inv(1, 2);
  }
}

// (Tried: AVX2 over the 3 columns or over 4 half-bonds; both slower than this scalar loop.)
/// H_p = sum_j (u_j - u_p) X_pj^T over the intact bonds of p, each element summed in row order.
template <int D>
inline void strain_sum_scalar(int p, const double* const* x0, const double* const* x,
                              const std::int32_t* row, const std::int32_t* nbr,
                              const std::int32_t* bond, const std::uint8_t* state,
                              double H[D][D]) {
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) H[a][b] = 0.0;
  for (int k = row[p]; k < row[p + 1]; ++k) {
    if (!(state[bond[k]] & kSpringIntact)) continue;
    const int j = nbr[k];
    double X[D], du[D];
    for (int c = 0; c < D; ++c) {
      X[c] = x0[c][j] - x0[c][p];
      du[c] = (x[c][j] - x[c][p]) - X[c];
    }
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) H[a][b] += du[a] * X[b];
  }
}

template <int D>
void strain_all(const std::vector<double>* x0v, const std::vector<double>* xv, const BondNetwork& bn,
                const std::vector<double>& a_inv, std::vector<double>& eps, int threads) {
  constexpr int S = sym_size(D);
  const int n = static_cast<int>(x0v[0].size());
  eps.resize(static_cast<std::size_t>(n) * S);
  // Raw pointers: the eps stores then cannot alias the inputs (no reloads in the loop).
  const double* x0[D];
  const double* x[D];
  for (int c = 0; c < D; ++c) { x0[c] = x0v[c].data(); x[c] = xv[c].data(); }
  const std::int32_t *row = bn.row.data(), *nbr = bn.nbr.data(), *bond = bn.bond.data();
  const std::uint8_t* state = bn.state.data();
  const double* ainv = a_inv.data();
  double* eout = eps.data();
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int p = 0; p < n; ++p) {
    double H[D][D];  // sum_j (u_j - u_i) X_ij^T
    strain_sum_scalar<D>(p, x0, x, row, nbr, bond, state, H);
    const double* ai = ainv + static_cast<std::size_t>(p) * S;
    double Ai[D][D];
    if constexpr (D == 2) {
      Ai[0][0] = ai[0]; Ai[1][1] = ai[1]; Ai[0][1] = Ai[1][0] = ai[2];
    } else {
      Ai[0][0] = ai[0]; Ai[1][1] = ai[1]; Ai[2][2] = ai[2];
      Ai[0][1] = Ai[1][0] = ai[3]; Ai[0][2] = Ai[2][0] = ai[4]; Ai[1][2] = Ai[2][1] = ai[5];
    }
    double G[D][D] = {};
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b)
        for (int c = 0; c < D; ++c) G[a][b] += H[a][c] * Ai[c][b];
    double* e = eout + static_cast<std::size_t>(p) * S;
    if constexpr (D == 2) {
      e[0] = G[0][0]; e[1] = G[1][1]; e[2] = 0.5 * (G[0][1] + G[1][0]);
    } else {
      e[0] = G[0][0]; e[1] = G[1][1]; e[2] = G[2][2];
      e[3] = 0.5 * (G[0][1] + G[1][0]);
      e[4] = 0.5 * (G[0][2] + G[2][0]);
      e[5] = 0.5 * (G[1][2] + G[2][1]);
    }
  }
}

}  // namespace

LocalStrainOperator::LocalStrainOperator(int dim, const std::vector<double>* x0,
                                         const BondNetwork& bonds)
    : dim_(dim), x0_(x0) {
  const std::size_t n = x0[0].size();
  a_inv_.assign(n * sym_size(dim), 0.0);
  for (std::size_t p = 0; p < n; ++p) update_particle(static_cast<int>(p), bonds);
}

void LocalStrainOperator::update_particle(int p, const BondNetwork& bonds) {
  double* out = &a_inv_[static_cast<std::size_t>(p) * sym_size(dim_)];
  if (dim_ == 2) invert_particle<2>(p, x0_, bonds, out);
  else invert_particle<3>(p, x0_, bonds, out);
}

void LocalStrainOperator::compute(const std::vector<double>* x, const BondNetwork& bonds,
                                  std::vector<double>& eps, int threads) const {
  if (dim_ == 2) strain_all<2>(x0_, x, bonds, a_inv_, eps, threads);
  else strain_all<3>(x0_, x, bonds, a_inv_, eps, threads);
}

std::size_t LocalStrainOperator::degenerate_count() const {
  const int S = sym_size(dim_);
  std::size_t n = 0;
  for (std::size_t p = 0; p < a_inv_.size() / S; ++p) n += (a_inv_[p * S] == 0.0);
  return n;
}

}  // namespace dlsm
