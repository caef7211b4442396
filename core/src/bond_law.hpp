// The bond force law in parts (paper eqs 8-13 and the DLSM shear spring), shared by the two
// force sweeps (scatter_sweep.hpp, gather_sweep.hpp) and the particle stress.
#pragma once
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "dlsm/bond_network.hpp"
#include "dlsm/events.hpp"
#include "dlsm/local_strain.hpp"

namespace dlsm::detail_ {

/// Everything the bond force law reads, as raw pointers (keeps the hot loop simple).
template <int D>
struct View {
  const double* x[D];
  const double* x0[D];
  const double* l0;
  const std::uint8_t* state;
  const double* eps;
  double kn, ks, air_entry, kappa, fail;
  bool spring_failure;
};

using Pending = std::vector<std::pair<std::int32_t, EventKind>>;

// The bond law, in parts: the force fb on particle o from bond b to particle q > o (normal
// spring + water bond, paper eqs 8-9; DLSM shear spring from the local strain). The force on q
// is exactly -fb, so each bond is computed once and scattered to both ends. bond_force runs all
// parts on one bond; the sweep (force_block) runs them in stages over a particle's bonds.

/// Normal spring + water bond tension over the bond length, F / r, and the elongation un.
template <bool Water>
inline double tension_over_length(const double kn, double L, std::uint8_t s, double r,
                                  double eps_s, double* un_out) {
  const double un = r - L;  // elongation, > 0 in tension
  double F;  // bond tension [N]
  if (s & kSpringIntact) {
    F = kn * un;
    if (Water && (s & kWaterIntact)) F += kn * eps_s * L;  // eq 9a: suction F^w = k_n eps_s l
  } else {
    F = un < 0.0 ? kn * un : 0.0;  // broken: compression-only contact
  }
  *un_out = un;
  return F / r;
}

/// Normal force fb = (F / r) dx of a bond with dx = x_q - x_o and length r.
template <int D, bool Water>
inline void normal_law_at(const View<D>& w, const double* dx, double r, int b, double eps_s,
                          double* fb, double* un_out) {
  const double g = tension_over_length<Water>(w.kn, w.l0[b], w.state[b], r, eps_s, un_out);
  for (int c = 0; c < D; ++c) fb[c] = g * dx[c];
}

/// Bond geometry: dx = x_q - x_o and its length r.
template <int D>
inline double bond_geometry(const View<D>& w, const double* xo, int q, double* dx) {
  double r2 = 0.0;
  for (int c = 0; c < D; ++c) { dx[c] = w.x[c][q] - xo[c]; r2 += dx[c] * dx[c]; }
  return std::sqrt(r2);
}

/// t = eps X for a symmetric eps (sym_size components) and returns sn = X . t / L^2: the parts
/// of the DLSM shear direction u_s = t - sn X. T is double, or Lanes for four bonds at once (the
/// same operations, so the same bits lane by lane).
template <int D, class T>
inline T strain_along(const T* e, const T* X, const T& L, T* t) {
  if constexpr (D == 2) {
    t[0] = e[0] * X[0] + e[2] * X[1];
    t[1] = e[2] * X[0] + e[1] * X[1];
  } else {
    t[0] = e[0] * X[0] + e[3] * X[1] + e[4] * X[2];
    t[1] = e[3] * X[0] + e[1] * X[1] + e[5] * X[2];
    t[2] = e[4] * X[0] + e[5] * X[1] + e[2] * X[2];
  }
  T xt{};  // zero, then the sum (a sum started at X[0] t[0] could differ in the sign of zero)
  for (int c = 0; c < D; ++c) xt += X[c] * t[c];
  return xt / (L * L);
}

/// DLSM shear spring of bond b from o to q (x0o, eo: o's reference position and strain): the
/// direction us = t - sn X of its force on o (times k_s / 2 in shear_law_at).
/// u_s = l0 (eps_b n0 - (n0 . eps_b n0) n0) with n0 = X / l0, X = x0_q - x0_o, written as
/// u_s = eps_b X - (X . eps_b X / l0^2) X (no per-component division). eps_b =
/// (eps_o + eps_q) / 2; the 1/2 moves to k_s (exact). Force +k_s u_s on o, -k_s u_s on q.
template <int D>
inline void shear_direction(const View<D>& w, const double* x0o, const double* eo, int q, int b,
                            double* us) {
  constexpr int S = sym_size(D);
  const double L = w.l0[b];
  const double* eq = w.eps + static_cast<std::size_t>(q) * S;
  double e[S], X[D], t[D];
  for (int k = 0; k < S; ++k) e[k] = eo[k] + eq[k];
  for (int c = 0; c < D; ++c) X[c] = w.x0[c][q] - x0o[c];
  const double sn = strain_along<D>(e, X, L, t);
  for (int c = 0; c < D; ++c) us[c] = t[c] - sn * X[c];
}

/// Shear part (adds to fb; us from shear_direction) and failure checks: air entry
/// u_n + eps_s l0 >= u_w* (eqs 10-12), spring failure u_n >= u* (eq 13).
template <int D, bool Shear, bool Water, bool Check>
inline void shear_law_at(const View<D>& w, const double* us, int b, double eps_s, double un,
                         double* fb, Pending* pend) {
  const double L = w.l0[b];
  const std::uint8_t s = w.state[b];
  const bool intact = s & kSpringIntact;
  if constexpr (Shear) {
    if (intact) {
      const double hks = 0.5 * w.ks;
      for (int c = 0; c < D; ++c) fb[c] += hks * us[c];
    }
  }
  if constexpr (Check) {
    if (Water && (s & kWaterIntact)) {
      const double limit = w.air_entry * L * ((s & kWeak) ? w.kappa : 1.0);
      if (un + eps_s * L >= limit) pend->emplace_back(b, EventKind::water_bond_failure);
    }
    if (w.spring_failure && intact && un >= w.fail * L)
      pend->emplace_back(b, EventKind::spring_failure);
  }
}

/// One bond's force on o, the parts in the order of the sweep (force_block).
template <int D, bool Shear, bool Water, bool Check>
inline void bond_force(const View<D>& w, int o, int q, int b, double eps_s, double* fb,
                       Pending* pend) {
  double xo[D], x0o[D], dx[D], un;
  for (int c = 0; c < D; ++c) { xo[c] = w.x[c][o]; x0o[c] = Shear ? w.x0[c][o] : 0.0; }
  const double* eo = Shear ? w.eps + static_cast<std::size_t>(o) * sym_size(D) : nullptr;
  double us[D] = {};
  const double r = bond_geometry<D>(w, xo, q, dx);
  if (Shear) shear_direction<D>(w, x0o, eo, q, b, us);
  normal_law_at<D, Water>(w, dx, r, b, eps_s, fb, &un);
  shear_law_at<D, Shear, Water, Check>(w, us, b, eps_s, un, fb, pend);
}

}  // namespace dlsm::detail_
