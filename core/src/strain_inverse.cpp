#include "strain_inverse.hpp"

// Eigen's scalar code, and (CMakeLists.txt) no auto-vectorisation of this file: Eigen's vector
// kernels, and GCC's vectoriser, which fuses multiply-adds (vfmaddsub) here despite
// -ffp-contract=off, give other last bits on other instruction sets. Results must not depend on
// the machine the engine was built for (test cross_build_bits). Eigen is used in this file only.
#define EIGEN_DONT_VECTORIZE
#include <Eigen/Dense>

#include "dlsm/local_strain.hpp"

namespace dlsm::detail_ {

namespace {
constexpr double kMinConditioning = 0.2;
}  // namespace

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

template void invert_particle<2>(int, const std::vector<double>*, const BondNetwork&, double*);
template void invert_particle<3>(int, const std::vector<double>*, const BondNetwork&, double*);

}  // namespace dlsm::detail_
