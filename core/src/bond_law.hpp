// The bond force law in parts (paper eqs 8-13 and the DLSM shear spring), shared by the two
// force sweeps (scatter_sweep.hpp, gather_sweep.hpp and its vector lanes) and the particle
// stress. Each rule of the law is written once, below, for one bond (T = double, B = bool) or
// four bonds as vector lanes (T = Lanes, B = Mask): the same operations, so the same bits lane
// by lane.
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
  // Drying as a process (Model::set_moisture, set_air_entry); nullptr in the paper's model:
  const double* particle_eps_s;  ///< each particle's eps_s; a bond's is the mean of its ends'
  const double* air_entry_of;    ///< each bond's own air-entry strain (replaces air_entry, kappa)
  const double* particle_suction;  ///< each particle's suction strain from a retention curve
  // Softening law only (FailureLaw::softening; never read by the brittle kernels):
  double* u_max;  ///< largest elongation of each bond so far [m]; the stepping sweep raises it
  double soft_start, soft_end;  ///< u* / l0 and u_f / l0 (kept where `fail` is zeroed)
};

using Pending = std::vector<std::pair<std::int32_t, EventKind>>;

/// A broken spring's force [N] at elongation un: compression-only contact, so crack faces
/// cannot pass through each other.
template <class T>
inline T contact_force(double kn, const T& un) {
  const T zero{};
  return un < zero ? T(kn * un) : zero;
}

/// The spring's tension [N] (brittle law, eqs 8 and 9b): k_n u_n while intact, else the contact.
template <class T, class B>
inline T spring_tension(double kn, const T& un, const B& intact) {
  return intact ? T(kn * un) : contact_force(kn, un);
}

/// F plus the water bond's suction F^w = k_n eps_s l0 (eq 9a; kne = k_n eps_s) where the spring
/// and its water bond are intact (`on`).
template <class T, class B>
inline T with_suction(const T& F, double kne, const T& L, const B& on) {
  return on ? T(F + kne * L) : F;
}

/// The shrinkage strain of the bond from o to q: eps_s of the drying clock, or with a moisture
/// field the mean of its ends' (the drying law applied locally).
template <int D>
inline double bond_shrinkage(const View<D>& w, int o, int q, double eps_s) {
  return w.particle_eps_s ? 0.5 * (w.particle_eps_s[o] + w.particle_eps_s[q]) : eps_s;
}

/// The suction strain that the air-entry test (eqs 10-12) reads for the bond from o to q: with a
/// retention curve (Model::set_suction_curve) the mean of its ends', else its shrinkage strain
/// e (the paper: eq 9a's suction is k_n e l0).
template <int D>
inline double bond_suction(const View<D>& w, int o, int q, double e) {
  return w.particle_suction ? 0.5 * (w.particle_suction[o] + w.particle_suction[q]) : e;
}

/// Air entry (eqs 10-12): the water bond's effective elongation u_n + eps_s l0 reaches
/// u_w* = air_entry l0, or kappa u_w* for a weak bond.
template <class T, class B>
inline B air_enters(const T& un, const T& L, double eps_s, double air_entry, double kappa,
                    const B& weak) {
  const T one = T{} + 1.0, k = T{} + kappa;
  return un + eps_s * L >= air_entry * L * (weak ? k : one);
}

/// Spring failure (eq 13): an intact spring's elongation reaches strain x l0 (u* = eps_t l0;
/// under the softening law u_f = eps_f l0, the end of the softening branch).
template <class T, class B>
inline B spring_fails(const T& un, const T& L, double strain, const B& intact) {
  return intact & (un >= strain * L);
}

// The bond law, in parts: the force fb on particle o from bond b to particle q > o (normal
// spring + water bond, paper eqs 8-9; DLSM shear spring from the local strain). The force on q
// is exactly -fb, so each bond is computed once and scattered to both ends. bond_force runs all
// parts on one bond; the sweep (force_block) runs them in stages over a particle's bonds.

/// Normal spring + water bond tension over the bond length, F / r, and the elongation un.
template <bool Water>
inline double tension_over_length(const double kn, double L, std::uint8_t s, double r,
                                  double eps_s, double* un_out) {
  const double un = r - L;  // elongation, > 0 in tension
  const bool intact = s & kSpringIntact;
  double F = spring_tension(kn, un, intact);  // bond tension [N]
  if (Water) F = with_suction(F, kn * eps_s, L, intact && (s & kWaterIntact));
  *un_out = un;
  return F / r;
}

// The softening law (FailureLaw::softening; docs/model.md, "Fracture energy (softening law)").
// The spring tension follows k_n u up to u* = eps_t l0, then the envelope falls linearly to 0
// at u_f = eps_f l0. With u_m the largest elongation reached (history, never decreasing), the
// spring unloads and reloads on the secant to the origin, k_n D' u with
// k_n D' = env(u_m) / u_m, and never regains strength; in compression it has k_n (crack faces
// in contact). Past u_f the spring is broken (a spring_failure event, then the compression-only
// contact of the brittle law). The energy a bond dissipates, summed over the bonds a plane
// crack cuts per unit area, is the fracture energy G_f: eps_f comes from G_f by
// fracture_softening_strain (calibration.cpp, where the per-lattice formula is derived).

/// Spring tension [N] of the softening law at elongation un, with m = max(u_m, un) the largest
/// elongation including this one, u* = us, u_f = uf.
inline double softening_tension(double kn, double us, double uf, double un, double m) {
  if (m <= us || un <= 0.0) return kn * un;  // elastic, or compression
  if (m >= uf) return 0.0;                   // fully open
  return kn * us * (uf - m) / ((uf - us) * m) * un;  // secant of the envelope at m
}

/// Energy [J] dissipated by a softening spring whose largest elongation is m: the area between
/// its loading path (k_n u to u*, then the falling envelope) and the unloading secant at m,
/// int_0^m env - env(m) m / 2 = (F* u_f / 2) (m - u*) / (u_f - u*) for u* < m < u_f, with
/// F* = k_n u*; 0 below u*, F* u_f / 2 (the whole area under the envelope) from u_f on.
inline double softening_dissipation(double kn, double us, double uf, double m) {
  if (m <= us) return 0.0;
  const double total = 0.5 * kn * us * uf;
  return m >= uf ? total : total * (m - us) / (uf - us);
}

/// tension_over_length under the softening law: the intact spring's tension from
/// softening_tension with the bond's history u_max.
template <int D, bool Water>
inline double soft_tension_over_length(const View<D>& w, int b, double r, double eps_s,
                                       double* un_out) {
  const double L = w.l0[b];
  const std::uint8_t s = w.state[b];
  const double un = r - L;
  const bool intact = s & kSpringIntact;
  double F = contact_force(w.kn, un);
  if (intact) {
    const double m = un > w.u_max[b] ? un : w.u_max[b];
    F = softening_tension(w.kn, w.soft_start * L, w.soft_end * L, un, m);
  }
  if (Water) F = with_suction(F, w.kn * eps_s, L, intact && (s & kWaterIntact));
  *un_out = un;
  return F / r;
}

/// Normal force fb = (F / r) dx of a bond with dx = x_q - x_o and length r.
template <int D, bool Water, bool Soft = false>
inline void normal_law_at(const View<D>& w, const double* dx, double r, int b, double eps_s,
                          double* fb, double* un_out) {
  double g;
  if constexpr (Soft) g = soft_tension_over_length<D, Water>(w, b, r, eps_s, un_out);
  else g = tension_over_length<Water>(w.kn, w.l0[b], w.state[b], r, eps_s, un_out);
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
/// u_n + s l0 >= u_w* (eqs 10-12; s the bond's suction strain, bond_suction), spring failure
/// u_n >= u* (eq 13; softening law: u_n >= u_f, and the bond's largest elongation u_max is
/// raised, read by no other bond of the sweep).
template <int D, bool Shear, bool Water, bool Check, bool Soft = false>
inline void shear_law_at(const View<D>& w, const double* us, int b, double suction, double un,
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
    // A bond's own air-entry strain, where drawn, enters as a one-valued threshold (x 1.0 exact).
    if (Water && (s & kWaterIntact) &&
        air_enters(un, L, suction, w.air_entry_of ? w.air_entry_of[b] : w.air_entry, w.kappa,
                   !w.air_entry_of && (s & kWeak)))
      pend->emplace_back(b, EventKind::water_bond_failure);
    if constexpr (Soft)
      if (intact && un > w.u_max[b]) w.u_max[b] = un;
    if (w.spring_failure && spring_fails(un, L, Soft ? w.soft_end : w.fail, intact))
      pend->emplace_back(b, EventKind::spring_failure);
  }
}

/// One bond's force on o, the parts in the order of the sweep (force_block).
template <int D, bool Shear, bool Water, bool Check, bool Soft = false>
inline void bond_force(const View<D>& w, int o, int q, int b, double eps_s, double* fb,
                       Pending* pend) {
  double xo[D], x0o[D], dx[D], un;
  for (int c = 0; c < D; ++c) { xo[c] = w.x[c][o]; x0o[c] = Shear ? w.x0[c][o] : 0.0; }
  const double* eo = Shear ? w.eps + static_cast<std::size_t>(o) * sym_size(D) : nullptr;
  double us[D] = {};
  const double r = bond_geometry<D>(w, xo, q, dx);
  if (Shear) shear_direction<D>(w, x0o, eo, q, b, us);
  const double e = bond_shrinkage<D>(w, o, q, eps_s);
  normal_law_at<D, Water, Soft>(w, dx, r, b, e, fb, &un);
  shear_law_at<D, Shear, Water, Check, Soft>(w, us, b, bond_suction<D>(w, o, q, e), un, fb, pend);
}

}  // namespace dlsm::detail_
