// The force sweep as a bond pass and a particle gather.
//
// A bond's force fb on its lower end o is computed once; on q it is exactly -fb. The bond pass
// computes each bond's quantity once (from the lower end, as the scatter sweep does) into a
// per-thread ring indexed by (the bond's ring row, o), and the gather then sums each particle's
// bonds itself, in the order in which the scatter sweep adds them (so the same bits, see
// block_start_entry): no scatter stores, and four consecutive particles with the same bond
// pattern run as vector lanes in both passes. Without shear (k_s = 0) the quantity is g = F / r
// (fb = g dx, and the gather forms g dx itself: one double per bond); with shear it is fb
// itself (D doubles per bond: normal spring + water bond + DLSM shear spring).
#pragma once
#include <algorithm>
#include <cstring>
#include <vector>

#include "bond_law.hpp"
#include "dlsm/gather_plan.hpp"
#include "lanes.hpp"
#include "parallel.hpp"

namespace dlsm::detail_ {

using lanes::Lanes;
using lanes::Mask;
using lanes::sqrt_lanes;
constexpr int kL = lanes::kLanes;
static_assert(kL == GatherPlan::kLanes, "the plan's lane groups are the vector width");

/// The ring of one thread: row s holds one double per lower end o, at
/// s * stride + (o & (len - 1)). Rows: without shear, g of the bonds in ring row s
/// (GatherPlan::ring_row); with shear, component c of their fb in row s D + c.
struct Ring {
  double* g;
  int len, stride;
  double& at(int s, int o) const { return g[static_cast<std::size_t>(s) * stride + (o & (len - 1))]; }
  const double* row(int s, int o) const { return &at(s, o); }
};

/// Strain components k of particles q .. q + 3 as lanes (eps is particle-major, N x S).
template <int S>
inline void load_strain_lanes(const double* eps, int q, Lanes* e) {
  const double* a = eps + static_cast<std::size_t>(q) * S;
  for (int k = 0; k < S; ++k) e[k] = Lanes{a[k], a[S + k], a[2 * S + k], a[3 * S + k]};
}

/// The two passes of the gather sweep, one unit (four particles as lanes, or one) at a time.
template <int D, bool Shear, bool Water, bool Check>
class GatherSweep {
 public:
  GatherSweep(const View<D>& w, const BondNetwork& bn, const GatherPlan& plan, const Ring& ring,
               double eps_s, Pending* pend)
      : w_(w), up_(bn.up.data()), jj_(bn.j.data()), row_(bn.row.data()), nbr_(bn.nbr.data()),
        up_lane_(plan.up_lane.data()), gather_lane_(plan.gather_lane.data()),
        slot_(plan.slot.data()), ring_row_(plan.ring_row.data()), ring_(ring), eps_s_(eps_s),
        kne_(w.kn * eps_s), hks_(0.5 * w.ks), block_(bn.block), pend_(pend) {}

  /// Bond pass of particle i's up-row (and i + 1 .. i + 3 with it where they share its offsets):
  /// the ring quantity of every bond, and (Check) the failure tests of paper eqs 10-13.
  /// Returns the next particle.
  int bond_unit(int i, int hi) {
    constexpr int S = sym_size(D);
    const int b0 = up_[i], m = up_[i + 1] - b0;
    if (up_lane_[i] && i + kL <= hi) {
      // Same offsets j - i: every position load is contiguous (bond_geometry,
      // tension_over_length, normal_law_at, shear_direction and shear_law_at, lane by lane).
      Lanes xo[D], x0o[D], eo[S];
      for (int c = 0; c < D; ++c) xo[c] = lanes::load(w_.x[c] + i);
      if (Shear) {
        for (int c = 0; c < D; ++c) x0o[c] = lanes::load(w_.x0[c] + i);
        load_strain_lanes<S>(w_.eps, i, eo);
      }
      int bt[kL];
      for (int t = 0; t < kL; ++t) bt[t] = up_[i + t];
      for (int s = 0; s < m; ++s) {
        const int q = jj_[b0 + s], row = ring_row_[b0 + s];  // the lanes' too (same offsets)
        Lanes r2 = {0.0, 0.0, 0.0, 0.0}, L, dx[D];
        for (int c = 0; c < D; ++c) {
          dx[c] = lanes::load(w_.x[c] + q) - xo[c];
          r2 += dx[c] * dx[c];
        }
        Mask st;
        for (int t = 0; t < kL; ++t) {
          L[t] = w_.l0[bt[t] + s];
          st[t] = w_.state[bt[t] + s];
        }
        const Mask zero_m = {0, 0, 0, 0};
        const auto bit = [&](long long b) { return reinterpret_cast<Mask>((st & b) != zero_m); };
        const Mask intact = bit(kSpringIntact), water = bit(kWaterIntact), weak = bit(kWeak);
        const Lanes r = sqrt_lanes(r2), un = r - L;
        Lanes F = spring_tension(w_.kn, un, intact);
        if (Water) F = with_suction(F, kne_, L, intact & water);
        const Lanes g = F / r;
        if (!Shear) {
          std::memcpy(&ring_.at(row, i), &g, sizeof g);
        } else {
          // shear_direction: u_s = t - sn X with t = eps_b X, eps_b = eps_o + eps_q.
          Lanes e[S], X[D], t[D];
          load_strain_lanes<S>(w_.eps, q, e);
          for (int k = 0; k < S; ++k) e[k] = eo[k] + e[k];
          for (int c = 0; c < D; ++c) X[c] = lanes::load(w_.x0[c] + q) - x0o[c];
          const Lanes sn = strain_along<D>(e, X, L, t);
          // normal_law_at, then shear_law_at's k_s / 2 u_s on intact springs.
          for (int c = 0; c < D; ++c) {
            Lanes fb = g * dx[c];
            fb = intact ? fb + hks_ * (t[c] - sn * X[c]) : fb;
            std::memcpy(&ring_.at(row * D + c, i), &fb, sizeof fb);
          }
        }
        if (Check) {
          // shear_law_at's failure tests, lane by lane: air entry (eqs 10-12), spring (eq 13).
          Mask air = {0, 0, 0, 0}, snap = {0, 0, 0, 0};
          if (Water) air = water & air_enters(un, L, eps_s_, w_.air_entry, w_.kappa, weak);
          if (w_.spring_failure) snap = spring_fails(un, L, w_.fail, intact);
          const Mask hit = air | snap;
          if (hit[0] | hit[1] | hit[2] | hit[3])
            for (int t = 0; t < kL; ++t) {
              if (air[t]) pend_->emplace_back(bt[t] + s, EventKind::water_bond_failure);
              if (snap[t]) pend_->emplace_back(bt[t] + s, EventKind::spring_failure);
            }
        }
      }
      return i + kL;
    }
    double xi[D], dx[D], un;
    for (int c = 0; c < D; ++c) xi[c] = w_.x[c][i];
    if (!Shear) {
      for (int s = 0; s < m; ++s) {
        const int b = b0 + s;
        const double r = bond_geometry<D>(w_, xi, jj_[b], dx);
        ring_.at(ring_row_[b], i) = tension_over_length<Water>(w_.kn, w_.l0[b], w_.state[b], r, eps_s_, &un);
        if (Check) check(b, un);
      }
      return i + 1;
    }
    double x0i[D];
    for (int c = 0; c < D; ++c) x0i[c] = w_.x0[c][i];
    const double* ei = w_.eps + static_cast<std::size_t>(i) * S;
    for (int s = 0; s < m; ++s) {  // bond_force's parts
      const int b = b0 + s, q = jj_[b];
      double us[D], fb[D];
      const double r = bond_geometry<D>(w_, xi, q, dx);
      shear_direction<D>(w_, x0i, ei, q, b, us);
      normal_law_at<D, Water>(w_, dx, r, b, eps_s_, fb, &un);
      shear_law_at<D, true, Water, Check>(w_, us, b, eps_s_, un, fb, pend_);
      for (int c = 0; c < D; ++c) ring_.at(ring_row_[b] * D + c, i) = fb[c];
    }
    return i + 1;
  }

  /// Gather of particle p (and p + 1 .. p + 3 where they share its offsets, rotation and
  /// slots): its bond forces from the ring, summed in block_start_entry's order, handed to
  /// sink.one(p, f) or sink.four(p, f). Returns the next particle.
  template <class Sink>
  int gather_unit(int p, int hi, Sink& sink) {
    const int k0 = row_[p], k1 = block_start_entry(row_, nbr_, p, block_), k2 = row_[p + 1];
    const int lo[2] = {k1, k0}, hi_[2] = {k2, k1};
    if constexpr (Shear) return gather_forces(p, hi, lo, hi_, sink);
    if (gather_lane_[p] && p + kL <= hi) {
      Lanes f[D], xp[D];
      for (int c = 0; c < D; ++c) { f[c] = Lanes{0.0, 0.0, 0.0, 0.0}; xp[c] = lanes::load(w_.x[c] + p); }
      for (int part = 0; part < 2; ++part)
        for (int k = lo[part]; k < hi_[part]; ++k) {
          const int q = nbr_[k];
          const Lanes g = lanes::load(ring_.row(slot_[k], std::min(p, q)));
          for (int c = 0; c < D; ++c) f[c] += g * (lanes::load(w_.x[c] + q) - xp[c]);
        }
      sink.four(p, f);
      return p + kL;
    }
    double f[D] = {}, xp[D];
    for (int c = 0; c < D; ++c) xp[c] = w_.x[c][p];
    for (int part = 0; part < 2; ++part)
      for (int k = lo[part]; k < hi_[part]; ++k) {
        const int q = nbr_[k];
        const double g = ring_.at(slot_[k], std::min(p, q));
        for (int c = 0; c < D; ++c) f[c] += g * (w_.x[c][q] - xp[c]);
      }
    sink.one(p, f);
    return p + 1;
  }

 private:
  /// gather_unit with fb in the ring: +fb where p is the lower end, -fb where it is the upper
  /// (the scatter sweep's fi += fb, f_j -= fb).
  template <class Sink>
  int gather_forces(int p, int hi, const int* lo, const int* hi_, Sink& sink) {
    if (gather_lane_[p] && p + kL <= hi) {
      Lanes f[D];
      for (int c = 0; c < D; ++c) f[c] = Lanes{0.0, 0.0, 0.0, 0.0};
      for (int part = 0; part < 2; ++part)
        for (int k = lo[part]; k < hi_[part]; ++k) {
          const int q = nbr_[k], row = slot_[k] * D;
          if (q > p)
            for (int c = 0; c < D; ++c) f[c] += lanes::load(ring_.row(row + c, p));
          else
            for (int c = 0; c < D; ++c) f[c] -= lanes::load(ring_.row(row + c, q));
        }
      sink.four(p, f);
      return p + kL;
    }
    double f[D] = {};
    for (int part = 0; part < 2; ++part)
      for (int k = lo[part]; k < hi_[part]; ++k) {
        const int q = nbr_[k], row = slot_[k] * D;
        if (q > p)
          for (int c = 0; c < D; ++c) f[c] += ring_.at(row + c, p);
        else
          for (int c = 0; c < D; ++c) f[c] -= ring_.at(row + c, q);
      }
    sink.one(p, f);
    return p + 1;
  }

  void check(int b, double un) {
    double unused[D];
    shear_law_at<D, false, Water, true>(w_, nullptr, b, eps_s_, un, unused, pend_);
  }

  const View<D> w_;  // a copy: the ring stores cannot alias it (no reloads)
  const std::int32_t *up_, *jj_, *row_, *nbr_;
  const std::uint8_t *up_lane_, *gather_lane_, *slot_, *ring_row_;
  const Ring ring_;
  const double eps_s_, kne_, hks_;
  const int block_;
  Pending* pend_;
};

/// Both passes over all particles on `threads` threads: thread t takes particles
/// [n t / T, n (t + 1) / T); first the bond pass (no checks) of the `reach` particles below,
/// whose bonds reach into its range; then, chunk by chunk, the bond pass and the gather. The
/// sums do not depend on the split. after(t, lo, hi) runs once every thread has gathered.
template <int D, bool Shear, bool Water, bool Check, class MakeSink, class After>
void gather_sweep(const View<D>& w, const BondNetwork& bn, const GatherPlan& plan,
                   std::vector<std::vector<double>>& rings, int threads, double eps_s,
                   std::vector<Pending>* pending, MakeSink&& make_sink, After&& after) {
  const int n = static_cast<int>(bn.n_particles());
#pragma omp parallel num_threads(threads)
  {
    const int t = omp_get_thread_num(), nt = omp_get_num_threads();
    const int lo = static_cast<int>(static_cast<long long>(n) * t / nt);
    const int hi = static_cast<int>(static_cast<long long>(n) * (t + 1) / nt);
    const Ring ring{rings[t].data(), plan.ring_len, plan.ring_stride()};
    Pending* pend = pending ? &(*pending)[t] : nullptr;
    auto sink = make_sink(lo);
    GatherSweep<D, Shear, Water, false> halo(w, bn, plan, ring, eps_s, nullptr);
    for (int i = std::max(0, lo - bn.reach); i < lo;) i = halo.bond_unit(i, lo);
    GatherSweep<D, Shear, Water, Check> sweep(w, bn, plan, ring, eps_s, pend);
    for (int c = lo; c < hi; c += GatherPlan::kChunk) {
      const int ce = std::min(hi, c + GatherPlan::kChunk);
      for (int i = c; i < ce;) i = sweep.bond_unit(i, ce);
      for (int p = c; p < ce;) p = sweep.gather_unit(p, ce, sink);
    }
#pragma omp barrier
    after(t, lo, hi);
  }
}

}  // namespace dlsm::detail_
