// A_p^-1 of the least-squares local strain (DLSM), per particle: the set-up of
// LocalStrainOperator, and again for both ends of every spring that breaks.
#pragma once
#include <vector>

#include "dlsm/bond_network.hpp"

namespace dlsm::detail_ {

/// A_p = sum_j X_pj X_pj^T over p's intact bonds (X = reference bond vector); writes A_p^-1 as
/// sym_size(D) components (xx, yy, [zz,] xy[, xz, yz]) into out, or zeros where A_p is singular
/// or badly conditioned (then p carries no strain; never NaN).
template <int D>
void invert_particle(int p, const std::vector<double>* x0, const BondNetwork& bn, double* out);

/// eps of particle p = sym(H A_p^-1), from H = sum_j (u_j - u_p) X_pj^T and invert_particle's
/// A_p^-1 (ai).
template <int D>
inline void strain_from_sum(const double H[D][D], const double* ai, double* e) {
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
  if constexpr (D == 2) {
    e[0] = G[0][0]; e[1] = G[1][1]; e[2] = 0.5 * (G[0][1] + G[1][0]);
  } else {
    e[0] = G[0][0]; e[1] = G[1][1]; e[2] = G[2][2];
    e[3] = 0.5 * (G[0][1] + G[1][0]);
    e[4] = 0.5 * (G[0][2] + G[2][0]);
    e[5] = 0.5 * (G[1][2] + G[2][1]);
  }
}

}  // namespace dlsm::detail_
