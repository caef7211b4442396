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
/// A_p^-1 (ai). T is double, or float for the float32 step (A_p^-1 rounded at use).
template <int D, class T>
inline void strain_from_sum(const T H[D][D], const double* ai, T* e) {
  T Ai[D][D];
  if constexpr (D == 2) {
    Ai[0][0] = T(ai[0]); Ai[1][1] = T(ai[1]); Ai[0][1] = Ai[1][0] = T(ai[2]);
  } else {
    Ai[0][0] = T(ai[0]); Ai[1][1] = T(ai[1]); Ai[2][2] = T(ai[2]);
    Ai[0][1] = Ai[1][0] = T(ai[3]); Ai[0][2] = Ai[2][0] = T(ai[4]); Ai[1][2] = Ai[2][1] = T(ai[5]);
  }
  T G[D][D] = {};
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b)
      for (int c = 0; c < D; ++c) G[a][b] += H[a][c] * Ai[c][b];
  const T half = T(0.5);
  if constexpr (D == 2) {
    e[0] = G[0][0]; e[1] = G[1][1]; e[2] = half * (G[0][1] + G[1][0]);
  } else {
    e[0] = G[0][0]; e[1] = G[1][1]; e[2] = G[2][2];
    e[3] = half * (G[0][1] + G[1][0]);
    e[4] = half * (G[0][2] + G[2][0]);
    e[5] = half * (G[1][2] + G[2][1]);
  }
}

}  // namespace dlsm::detail_
