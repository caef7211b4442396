// The bond law of the float32 step (ModelParameters.precision = float32): paper eqs 8-13 and
// the DLSM shear spring as in bond_law.hpp, in single precision and displacement form.
//
// A bond's vector is dx = X + du, with X = x0_j - x0_i stored per bond (rounded to float once)
// and du = u_j - u_i. Its elongation is not r - l0, which cancels: with un ~ 1e-4 l0, float32's
// rounding of r (6e-8 l0) would be 6e-4 of un. Instead un = (r^2 - |X|^2) / (r + |X|) =
// (2 X.du + du.du) / (r + l0): no cancellation, and exactly 0 at du = 0 (the reference state is
// stress-free in float32 too).
#pragma once
#include <cmath>
#include <cstdint>

#include "bond_law.hpp"

namespace dlsm::detail_ {

/// What the float32 bond law reads.
template <int D>
struct SingleView {
  const float* u[D];  ///< displacements
  const float* X[D];  ///< bond reference vectors
  const float* l0;
  const std::uint8_t* state;
  const float* eps;   ///< local strain, N x sym_size
  float kn, hks, air_entry, kappa, fail;  ///< hks = k_s / 2 (the shear spring's 1/2, as bond_law.hpp)
  bool spring_failure;
};

/// Force fb on o of bond b from o to q (uo, eo: o's displacement and strain), and (Check) the
/// failure tests: air entry u_n + eps_s l0 >= u_w* (eqs 10-12), spring failure u_n >= u* (eq 13).
template <int D, bool Shear, bool Water, bool Check>
inline void single_bond_force(const SingleView<D>& w, const float* uo, const float* eo, int q,
                              int b, float eps_s, float* fb, Pending* pend) {
  const float L = w.l0[b];
  const std::uint8_t s = w.state[b];
  const bool intact = s & kSpringIntact;
  float X[D], dx[D], r2 = 0.0f, xdu = 0.0f, du2 = 0.0f;
  for (int c = 0; c < D; ++c) {
    X[c] = w.X[c][b];
    const float du = w.u[c][q] - uo[c];
    dx[c] = X[c] + du;
    r2 += dx[c] * dx[c];
    xdu += X[c] * du;
    du2 += du * du;
  }
  const float r = std::sqrt(r2);
  const float un = (2.0f * xdu + du2) / (r + L);  // elongation, > 0 in tension (eq 8)
  float F;  // bond tension [N]
  if (intact) {
    F = w.kn * un;
    if (Water && (s & kWaterIntact)) F += w.kn * eps_s * L;  // eq 9a: suction k_n eps_s l
  } else {
    F = un < 0.0f ? w.kn * un : 0.0f;  // broken: compression-only contact
  }
  const float g = F / r;
  for (int c = 0; c < D; ++c) fb[c] = g * dx[c];
  if constexpr (Shear) {
    // bond_law.hpp: shear_direction, u_s = eps_b X - (X . eps_b X / l0^2) X, eps_b = eps_o + eps_q.
    constexpr int S = sym_size(D);
    const float* eq = w.eps + static_cast<std::size_t>(q) * S;
    float e[S], t[D];
    for (int k = 0; k < S; ++k) e[k] = eo[k] + eq[k];
    const float sn = strain_along<D>(e, X, L, t);
    if (intact)
      for (int c = 0; c < D; ++c) fb[c] += w.hks * (t[c] - sn * X[c]);
  }
  if constexpr (Check) {
    if (Water && (s & kWaterIntact)) {
      const float limit = w.air_entry * L * ((s & kWeak) ? w.kappa : 1.0f);
      if (un + eps_s * L >= limit) pend->emplace_back(b, EventKind::water_bond_failure);
    }
    if (w.spring_failure && intact && un >= w.fail * L)
      pend->emplace_back(b, EventKind::spring_failure);
  }
}

}  // namespace dlsm::detail_
