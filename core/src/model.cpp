#include "dlsm/model.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "dlsm/errors.hpp"

#ifdef DLSM_HAVE_OPENMP
#include <omp.h>
#else
inline int omp_get_thread_num() { return 0; }
inline int omp_get_max_threads() { return 1; }
inline int omp_get_num_threads() { return 1; }
#endif

namespace dlsm {

namespace detail_ {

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

}  // namespace detail_

namespace {

using detail_::View;

constexpr int kBlock = 4096;  // fixed reduction blocks: sums independent of the thread count

/// Deterministic parallel sum of term(p) over p in [0, n): fixed blocks, then a serial sum.
template <class Term>
double block_sum(std::size_t n, int threads, Term term) {
  const std::size_t nb = (n + kBlock - 1) / kBlock;
  std::vector<double> part(nb, 0.0);
#pragma omp parallel for schedule(static) num_threads(threads)
  for (std::size_t b = 0; b < nb; ++b) {
    double s = 0.0;
    const std::size_t hi = std::min(n, (b + 1) * kBlock);
    for (std::size_t p = b * kBlock; p < hi; ++p) s += term(p);
    part[b] = s;
  }
  double s = 0.0;
  for (double v : part) s += v;
  return s;
}

template <int D>
inline void load_sym(const double* e, double E[D][D]) {
  if constexpr (D == 2) {
    E[0][0] = e[0]; E[1][1] = e[1]; E[0][1] = E[1][0] = e[2];
  } else {
    E[0][0] = e[0]; E[1][1] = e[1]; E[2][2] = e[2];
    E[0][1] = E[1][0] = e[3]; E[0][2] = E[2][0] = e[4]; E[1][2] = E[2][1] = e[5];
  }
}

/// Bond scatter over the fixed blocks of `bn` on `threads` threads. inner(k, tid): the bonds with
/// both ends in block k; cross(k, tid): the bonds from block k to block k + 1; done(k, tid): runs
/// once every bond touching block k has been swept. Every block receives inner(k), then the
/// even-numbered of cross(k - 1) / cross(k), then the odd one: a fixed order for any thread
/// count, so the sums are bitwise equal. Threads own contiguous blocks and run the crosses
/// between their own blocks at once (data still in cache); the others follow after barriers
/// (even crosses, then odd: each touches two blocks, so same-parity crosses never overlap).
template <class Inner, class Cross, class Done>
void sweep_blocks(const BondNetwork& bn, int threads, Inner&& inner, Cross&& cross, Done&& done) {
  const int nb = bn.n_blocks();
  if (nb == 0) return;
  std::vector<unsigned char> crossed(nb, 0), finished(nb, 0);
#pragma omp parallel num_threads(std::min(threads, nb))
  {
    const int tid = omp_get_thread_num(), nt = omp_get_num_threads();
    // Thread t owns blocks [nb t / nt, nb (t + 1) / nt).
    const auto first = [&](int t) { return static_cast<int>(static_cast<long long>(nb) * t / nt); };
    const auto owner = [&](int k) {
      return static_cast<int>((static_cast<long long>(k + 1) * nt - 1) / nb);
    };
    const int b0 = first(tid), b1 = first(tid + 1);
    // cross(m) runs in this thread's first pass if both its blocks are ours and, when m is odd,
    // also the even crosses next to it (m - 1, m + 1, where they exist).
    const auto local = [&](int m) {
      return owner(m) == owner(m + 1) &&
             (m % 2 == 0 || (owner(m - 1) == owner(m) && (m + 2 >= nb || owner(m + 2) == owner(m))));
    };
    const auto complete = [&](int q) {
      return (q == 0 || crossed[q - 1]) && (q == nb - 1 || crossed[q]);
    };
    for (int k = b0; k < b1; ++k) {
      inner(k, tid);
      // Crosses now possible: m = k - 1 if even (needs inner(k - 1), inner(k)), then the odd
      // ones whose even neighbours are done (m = k - 2, or m = k - 1 next to the last block).
      const int m0 = std::max(b0, k - 2);
      for (int m = m0; m <= k - 1; ++m)
        if (m % 2 == 0 && !crossed[m] && local(m)) { cross(m, tid); crossed[m] = 1; }
      for (int m = m0; m <= k - 1; ++m)
        if (m % 2 == 1 && !crossed[m] && local(m) && (m + 1 >= nb - 1 || crossed[m + 1])) {
          cross(m, tid);
          crossed[m] = 1;
        }
      for (int q = m0; q <= k; ++q)
        if (!finished[q] && complete(q)) { done(q, tid); finished[q] = 1; }
    }
#pragma omp barrier
    // The rest: an unfinished block has a deferred cross; it is complete after its odd cross
    // (or its only cross, at either end of the lattice).
#pragma omp for schedule(static)
    for (int m = 0; m < nb - 1; m += 2)
      if (!crossed[m]) {
        cross(m, tid);
        if (m == 0 && !finished[0]) done(0, tid);
        if (m + 1 == nb - 1 && !finished[m + 1]) done(m + 1, tid);
      }
#pragma omp for schedule(static) nowait
    for (int m = 1; m < nb - 1; m += 2)
      if (!crossed[m]) {
        cross(m, tid);
        if (!finished[m]) done(m, tid);
        if (!finished[m + 1]) done(m + 1, tid);
      }
  }
}

using Pending = std::vector<std::pair<std::int32_t, std::int8_t>>;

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
  double e[S], X[D], t[D], xt = 0.0;
  for (int k = 0; k < S; ++k) e[k] = eo[k] + eq[k];
  for (int c = 0; c < D; ++c) X[c] = w.x0[c][q] - x0o[c];
  if constexpr (D == 2) {
    t[0] = e[0] * X[0] + e[2] * X[1];
    t[1] = e[2] * X[0] + e[1] * X[1];
  } else {
    t[0] = e[0] * X[0] + e[3] * X[1] + e[4] * X[2];
    t[1] = e[3] * X[0] + e[1] * X[1] + e[5] * X[2];
    t[2] = e[4] * X[0] + e[5] * X[1] + e[2] * X[2];
  }
  for (int c = 0; c < D; ++c) xt += X[c] * t[c];
  const double sn = xt / (L * L);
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
      if (un + eps_s * L >= limit) pend->emplace_back(b, 1);
    }
    if (w.spring_failure && intact && un >= w.fail * L) pend->emplace_back(b, 2);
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

/// Bond sweep of block [lo, hi) in bond order (Cross: the bonds from it to the next block, whose
/// lower ends lie within `reach` of hi): each bond force is computed once, +fb on i, -fb on j.
/// f of the block is zeroed first: every contribution to it comes later (sweep_blocks).
template <int D, bool Shear, bool Water, bool Check, bool Cross>
inline void force_block(const View<D>& wr, const std::int32_t* up, const std::int32_t* split,
                        const std::int32_t* jj, int lo, int hi, int reach, double eps_s,
                        double* const* fv, Pending* pend) {
  const View<D> w = wr;  // a local copy: the force stores cannot alias it (no reloads)
  double* __restrict f[D];
  for (int c = 0; c < D; ++c) f[c] = fv[c];
  if (!Cross)
    for (int c = 0; c < D; ++c) std::fill(f[c] + lo, f[c] + hi, 0.0);
  constexpr int S = sym_size(D);
  for (int i = Cross ? std::max(lo, hi - reach) : lo; i < hi; ++i) {
    if (Cross && split[i] == up[i + 1]) continue;  // no bond of i leaves the block
    double fi[D], xi[D], x0i[D], ei[S];
    for (int c = 0; c < D; ++c) {
      fi[c] = f[c][i]; xi[c] = w.x[c][i]; x0i[c] = Shear ? w.x0[c][i] : 0.0;
    }
    for (int k = 0; k < S; ++k) ei[k] = Shear ? w.eps[std::size_t(i) * S + k] : 0.0;
    const int b_end = Cross ? up[i + 1] : split[i];
    // In stages of up to kStage bonds: first every bond's length and shear direction
    // (independent square roots and divisions, so they overlap), then the forces. The same
    // operations on the same values as one bond at a time, so the same bits. (A separate stage
    // for the F / r divisions measured slower.)
    constexpr int kStage = 16;
    for (int b0 = Cross ? split[i] : up[i]; b0 < b_end; b0 += kStage) {
      const int m = std::min(kStage, b_end - b0);
      double dxs[kStage][D], rs[kStage], uss[kStage][D];
      for (int k = 0; k < m; ++k) {
        rs[k] = bond_geometry<D>(w, xi, jj[b0 + k], dxs[k]);
        if (Shear) shear_direction<D>(w, x0i, ei, jj[b0 + k], b0 + k, uss[k]);
      }
      for (int k = 0; k < m; ++k) {
        const int b = b0 + k, j = jj[b];
        double fb[D], un;
        normal_law_at<D, Water>(w, dxs[k], rs[k], b, eps_s, fb, &un);
        shear_law_at<D, Shear, Water, Check>(w, uss[k], b, eps_s, un, fb, pend);
        for (int c = 0; c < D; ++c) { fi[c] += fb[c]; f[c][j] -= fb[c]; }
      }
    }
    for (int c = 0; c < D; ++c) f[c][i] = fi[c];
  }
}

/// All bond forces into f (zeroed here) with the fixed-block sweep; then done(k, tid) per block.
template <int D, bool Shear, bool Water, bool Check, class Done>
void sweep_forces(const View<D>& w, const BondNetwork& bn, int threads, double eps_s,
                  double* const* f, std::vector<Pending>* pending, std::vector<int>* ids,
                  Done&& done) {
  const int n = static_cast<int>(bn.n_particles()), B = bn.block, reach = bn.reach;
  const std::int32_t *up = bn.up.data(), *split = bn.split.data(), *jj = bn.j.data();
  auto pend = [&](int tid) { return pending ? &(*pending)[tid] : nullptr; };
  sweep_blocks(
      bn, threads,
      [&](int k, int tid) {
        if (ids) (*ids)[k] = tid;
        force_block<D, Shear, Water, Check, false>(w, up, split, jj, k * B, std::min(n, (k + 1) * B),
                                                   reach, eps_s, f, pend(tid));
      },
      [&](int k, int tid) {
        force_block<D, Shear, Water, Check, true>(w, up, split, jj, k * B, (k + 1) * B, reach, eps_s, f,
                                                  pend(tid));
      },
      done);
}

}  // namespace

Model::Model(const Lattice& lattice, const ModelParameters& params, const Restraints& restraints,
             const std::vector<std::int32_t>& weak_bonds)
    : dim_(lattice.dim), p_(params), restraints_(restraints) {
  if (dim_ != 2 && dim_ != 3) throw_invalid("lattice dimension", dim_, "2 or 3");
  const std::size_t n = lattice.n_particles();
  if (n < 2) throw_invalid("number of particles", n, "at least 2");
  require_range("material.k_n (normal stiffness, N/m)", p_.k_n, 0.0, INFINITY);
  require_range("material.k_s (shear stiffness, N/m)", p_.k_s, 0.0, INFINITY, true);
  require_range("material.density (kg/m^3)", p_.density, 0.0, INFINITY);
  require_range("solver.damping (coefficient, 1/s)", p_.damping, 0.0, INFINITY, true);
  require_range("solver.dt_safety (fraction of the stability limit)", p_.dt_safety, 0.0, 1.0,
                false, true);
  require_range("solver.dt (s)", p_.dt, 0.0, INFINITY, true);
  set_hold_steps(p_.hold_steps);
  if (p_.water_bonds) {
    if (p_.drying_steps < 0) throw_invalid("solver.steps (drying duration in steps)", p_.drying_steps, ">= 1");
    if (p_.drying_steps > 0) p_.drying.tau = 1.0;  // placeholder until dt is known
    p_.drying.validate();
    require_range("material.air_entry_strain (sigma_s*/E)", p_.air_entry_strain, 0.0, INFINITY);
    require_range("heterogeneity.kappa (weak air-entry factor)", p_.weak_factor, 0.0, 1.0, true,
                  true);
  }
  if (p_.spring_failure)
    require_range("material.failure_strain (sigma_t*/E)", p_.failure_strain, 0.0, INFINITY);
  restraints_.validate(n);

  cell_volume_ = lattice.volume / n;
  mass_ = p_.density * cell_volume_;
  spacing_ = lattice.spacing;
  for (int c = 0; c < 3; ++c) {
    x0_[c] = lattice.x0[c];
    x_[c] = lattice.x0[c];
    v_[c].assign(dim_ > c ? n : 0, 0.0);
    if (c >= dim_) { x0_[c].clear(); x_[c].clear(); }
  }
  bonds_ = BondNetwork(lattice, p_.water_bonds);
  for (std::int32_t b : weak_bonds) {
    if (b < 0 || static_cast<std::size_t>(b) >= bonds_.size())
      throw_invalid("weak bond index", b, "0 <= index < n_bonds");
    bonds_.state[b] |= kWeak;
  }
  if (shear_on()) strain_op_ = LocalStrainOperator(dim_, x0_, bonds_);
  prepare_sweep();
  set_threads(omp_get_max_threads());

  const double dt_crit = stable_dt();
  if (p_.dt == 0.0) {
    p_.dt = p_.dt_safety * dt_crit;
  } else if (p_.dt > dt_crit) {
    std::ostringstream os;
    os << "solver.dt = " << p_.dt << " s is above the stability limit 2/omega_max = " << dt_crit
       << " s of this lattice (explicit central differences diverge): allowed (0, " << dt_crit
       << "]; leave solver.dt unset to use dt_safety x the limit";
    throw InvalidParameter(os.str());
  }
  if (p_.water_bonds && p_.drying_steps > 0) p_.drying.tau = p_.drying_steps * p_.dt;
}

void Model::set_threads(int n) {
  if (n < 1 || n > 1024) throw_invalid("threads", n, "1..1024");
  threads_ = n;
  pending_.assign(n, {});
}

void Model::prepare_sweep() {
  work_.assign(n_particles() * dim_, 0.0);  // bond forces of the step
  // Restraints by particle, cut at the sweep blocks: each block applies its own after its forces.
  const int nb = bonds_.n_blocks();
  restraint_order_.resize(restraints_.size());
  std::iota(restraint_order_.begin(), restraint_order_.end(), 0);
  std::stable_sort(restraint_order_.begin(), restraint_order_.end(), [&](int a, int b) {
    return restraints_.particle[a] < restraints_.particle[b];
  });
  restraint_block_.assign(nb + 1, 0);
  for (std::size_t r = 0; r < restraints_.size(); ++r)
    ++restraint_block_[restraints_.particle[r] / bonds_.block + 1];
  std::partial_sum(restraint_block_.begin(), restraint_block_.end(), restraint_block_.begin());
}

void Model::set_hold_steps(std::int64_t n) {
  if (n < 0) throw_invalid("solver.hold_steps (drying hold after a failure)", n, ">= 0");
  p_.hold_steps = n;
}

template <int D>
View<D> Model::view(const std::vector<double>* x, const std::vector<double>& eps) const {
  View<D> w;
  for (int c = 0; c < D; ++c) { w.x[c] = x[c].data(); w.x0[c] = x0_[c].data(); }
  w.l0 = bonds_.l0.data(); w.state = bonds_.state.data(); w.eps = eps.data();
  w.kn = p_.k_n; w.ks = p_.k_s; w.air_entry = p_.air_entry_strain; w.kappa = p_.weak_factor;
  w.fail = p_.failure_strain; w.spring_failure = p_.spring_failure;
  return w;
}

template <int D, bool Shear, bool Water, bool Check>
void Model::step_kernel(double eps_s) {
  const View<D> w = view<D>(x_, eps_);
  const int n = static_cast<int>(n_particles()), B = bonds_.block;
  const double dt = p_.dt, ch = 0.5 * p_.damping * dt;
  // Central differences with mass-proportional damping treated implicitly-averaged:
  // v+ = ((1 - c dt/2) v- + dt f / m) / (1 + c dt/2), stable for any c >= 0.
  const double a1 = (1.0 - ch) / (1.0 + ch), a2 = dt / (mass_ * (1.0 + ch));
  double* v[D];
  double* x[D];
  double* f[D];
  for (int c = 0; c < D; ++c) {
    v[c] = v_[c].data(); x[c] = x_[c].data(); f[c] = work_.data() + std::size_t(c) * n;
  }
  thread_ids_.assign(bonds_.n_blocks(), -1);
  // A block's forces are final once every bond touching it is swept: then its velocities, its
  // restraint springs and its positions (no later bond reads them this step).
  sweep_forces<D, Shear, Water, Check>(w, bonds_, threads_, eps_s, f, &pending_, &thread_ids_,
                                       [&](int k, int) {
    const int lo = k * B, hi = std::min(n, (k + 1) * B);
    for (int c = 0; c < D; ++c)
      for (int i = lo; i < hi; ++i) v[c][i] = a1 * v[c][i] + a2 * f[c][i];
    for (int q = restraint_block_[k]; q < restraint_block_[k + 1]; ++q) {
      const int r = restraint_order_[q];
      const int p = restraints_.particle[r];
      const double kr = restraints_.stiffness[r];
      double fr[D] = {}, du[D] = {}, f2 = 0.0;
      for (int c = 0; c < D; ++c) {
        if (!(restraints_.mask[r] >> c & 1)) continue;
        du[c] = x[c][p] - x0_[c][p] - restraints_.anchor[c][r];
        fr[c] = -kr * du[c];
        f2 += fr[c] * fr[c];
      }
      const double cap = restraints_.capacity[r];
      if (f2 > cap * cap) {  // slip: return mapping onto |f| = cap
        const double scale = cap / std::sqrt(f2);
        for (int c = 0; c < D; ++c) {
          restraints_.anchor[c][r] += du[c] * (1.0 - scale);
          fr[c] *= scale;
        }
      }
      for (int c = 0; c < D; ++c) v[c][p] += a2 * fr[c];
    }
    for (int c = 0; c < D; ++c)
      for (int i = lo; i < hi; ++i) x[c][i] += dt * v[c][i];
  });
}

void Model::one_step() {
  const double eps_s = p_.water_bonds ? p_.drying.shrinkage_strain(drying_time()) : 0.0;
  if (shear_on()) strain_op_.compute(x_, bonds_, eps_, threads_);
  const bool sh = shear_on(), wa = p_.water_bonds, ch = check_on();
  // Each law is compiled in only where the scene uses it.
#define DLSM_CASE(D)                                                         \
  if (sh && wa) step_kernel<D, true, true, true>(eps_s);                     \
  else if (sh && ch) step_kernel<D, true, false, true>(eps_s);               \
  else if (sh) step_kernel<D, true, false, false>(eps_s);                    \
  else if (wa) step_kernel<D, false, true, true>(eps_s);                     \
  else if (ch) step_kernel<D, false, false, true>(eps_s);                    \
  else step_kernel<D, false, false, false>(eps_s);
  if (dim_ == 2) { DLSM_CASE(2) } else { DLSM_CASE(3) }
#undef DLSM_CASE
  const std::size_t n_events = events_.size();
  if (ch) apply_failures();
  if (p_.hold_steps > 0) {
    for (std::size_t e = n_events; e < events_.size(); ++e)
      if (events_[e].kind == 2) hold_left_ = p_.hold_steps;
    if (hold_left_ > 0) { --hold_left_; ++held_steps_; }
  }
  ++step_;
}

void Model::apply_failures() {
  std::vector<std::pair<std::int32_t, std::int8_t>> all;
  for (auto& p : pending_) { all.insert(all.end(), p.begin(), p.end()); p.clear(); }
  if (all.empty()) return;
  std::sort(all.begin(), all.end());  // bond order, whatever thread found them
  const double t = time();
  const double w = p_.water_bonds ? p_.drying.water_content(drying_time()) : 0.0;
  for (const auto& [b, kind] : all) {
    events_.push_back({step_, t, w, b, kind});
    if (kind == 1) {
      bonds_.state[b] &= ~kWaterIntact;
    } else {
      // The crack takes the water bond with it (no event: C7 asks whether it had failed first).
      bonds_.state[b] &= ~(kSpringIntact | kWaterIntact);
      if (shear_on()) {
        strain_op_.update_particle(bonds_.i[b], bonds_);
        strain_op_.update_particle(bonds_.j[b], bonds_);
      }
    }
  }
}

void Model::check_health() const {
  const double limit = 0.25 * spacing_ / p_.dt;  // a quarter spacing per step is runaway
  for (int c = 0; c < dim_; ++c)
    for (std::size_t i = 0; i < v_[c].size(); ++i) {
      const double vi = v_[c][i];
      if (!(std::abs(vi) < limit)) {
        std::ostringstream os;
        os << "numerical instability at step " << step_ << ": particle " << i
           << (vi != vi ? " has a NaN velocity" : " moves more than d/4 per step")
           << " (|v| = " << std::abs(vi) << " m/s, dt = " << p_.dt
           << " s); lower solver.dt_safety or check the stiffness contrast";
        throw NumericalInstability(os.str());
      }
    }
}

void Model::advance(std::int64_t n) {
  if (n < 0) throw_invalid("steps", n, ">= 0");
  for (std::int64_t s = 0; s < n; ++s) {
    one_step();
    if ((step_ & 63) == 0 || s + 1 == n) check_health();
  }
}

template <int D, bool Shear, bool Water>
void Model::force_kernel(const std::vector<double>* x, double eps_s, std::vector<double>* f) const {
  std::vector<double> eps;
  if (Shear) strain_op_.compute(x, bonds_, eps, threads_);
  View<D> w = view<D>(x, eps);
  w.air_entry = 0; w.kappa = 1; w.fail = 0; w.spring_failure = false;
  const std::size_t n = n_particles();
  double* fp[D];
  for (int c = 0; c < D; ++c) { f[c].assign(n, 0.0); fp[c] = f[c].data(); }
  sweep_forces<D, Shear, Water, false>(w, bonds_, threads_, eps_s, fp, nullptr, nullptr,
                                       [](int, int) {});
}

void Model::forces_at(const std::vector<double>* x, double eps_s, bool water,
                      std::vector<double>* f) const {
  const bool sh = shear_on();
  if (dim_ == 2) {
    if (sh && water) force_kernel<2, true, true>(x, eps_s, f);
    else if (sh) force_kernel<2, true, false>(x, eps_s, f);
    else if (water) force_kernel<2, false, true>(x, eps_s, f);
    else force_kernel<2, false, false>(x, eps_s, f);
  } else {
    if (sh && water) force_kernel<3, true, true>(x, eps_s, f);
    else if (sh) force_kernel<3, true, false>(x, eps_s, f);
    else if (water) force_kernel<3, false, true>(x, eps_s, f);
    else force_kernel<3, false, false>(x, eps_s, f);
  }
}

void Model::restraint_forces(const std::vector<double>* x, std::vector<double>* f) const {
  for (std::size_t r = 0; r < restraints_.size(); ++r) {
    const int p = restraints_.particle[r];
    for (int c = 0; c < dim_; ++c)
      if (restraints_.mask[r] >> c & 1)
        f[c][p] -= restraints_.stiffness[r] * (x[c][p] - x0_[c][p] - restraints_.anchor[c][r]);
  }
}

void Model::compute_forces(std::vector<double>* f) const {
  const double eps_s = p_.water_bonds ? p_.drying.shrinkage_strain(drying_time()) : 0.0;
  forces_at(x_, eps_s, p_.water_bonds, f);
  restraint_forces(x_, f);
}

double Model::kinetic_energy() const {
  return block_sum(n_particles(), threads_, [&](std::size_t p) {
    double s = 0.0;
    for (int c = 0; c < dim_; ++c) s += v_[c][p] * v_[c][p];
    return 0.5 * mass_ * s;
  });
}

double Model::elastic_energy() const {
  const BondNetwork& bn = bonds_;
  double e = block_sum(n_bonds(), threads_, [&](std::size_t b) {
    double r2 = 0.0;
    for (int c = 0; c < dim_; ++c) {
      const double dx = x_[c][bn.j[b]] - x_[c][bn.i[b]];
      r2 += dx * dx;
    }
    const double un = std::sqrt(r2) - bn.l0[b];
    const bool intact = bn.state[b] & kSpringIntact;
    return (intact || un < 0.0) ? 0.5 * p_.k_n * un * un : 0.0;
  });
  if (shear_on()) {
    std::vector<double> eps;
    strain_op_.compute(x_, bn, eps, threads_);
    const int S = sym_size(dim_), D = dim_;
    e += block_sum(n_bonds(), threads_, [&](std::size_t b) {
      if (!(bn.state[b] & kSpringIntact)) return 0.0;
      double n0[3], t[3] = {0, 0, 0}, sn = 0.0, E[3][3];
      for (int c = 0; c < D; ++c) n0[c] = (x0_[c][bn.j[b]] - x0_[c][bn.i[b]]) / bn.l0[b];
      double e2[6];
      for (int s = 0; s < S; ++s)
        e2[s] = 0.5 * (eps[bn.i[b] * S + s] + eps[bn.j[b] * S + s]);
      if (D == 2) {
        E[0][0] = e2[0]; E[1][1] = e2[1]; E[0][1] = E[1][0] = e2[2];
      } else {
        load_sym<3>(e2, E);
      }
      for (int a = 0; a < D; ++a) {
        for (int c = 0; c < D; ++c) t[a] += E[a][c] * n0[c];
        sn += n0[a] * t[a];
      }
      double us2 = 0.0;
      for (int c = 0; c < D; ++c) {
        const double us = bn.l0[b] * (t[c] - sn * n0[c]);
        us2 += us * us;
      }
      return 0.5 * p_.k_s * us2;
    });
  }
  for (std::size_t r = 0; r < restraints_.size(); ++r) {
    const int p = restraints_.particle[r];
    for (int c = 0; c < dim_; ++c)
      if (restraints_.mask[r] >> c & 1) {
        const double du = x_[c][p] - x0_[c][p] - restraints_.anchor[c][r];
        e += 0.5 * restraints_.stiffness[r] * du * du;
      }
  }
  return e;
}

template <int D, bool Shear, bool Water>
void Model::stress_of(int p, std::vector<double>& sigma) const {
  // The engine's own bond force law (bond_force), bond by bond, so the patch tests check it.
  std::vector<double> eps;
  if (Shear) strain_op_.compute(x_, bonds_, eps, threads_);
  const View<D> w = view<D>(x_, eps);
  const double eps_s = Water ? p_.drying.shrinkage_strain(drying_time()) : 0.0;
  for (int k = bonds_.row[p]; k < bonds_.row[p + 1]; ++k) {
    const int j = bonds_.nbr[k];
    double f[D];  // force on p from this bond
    bond_force<D, Shear, Water, false>(w, p, j, bonds_.bond[k], eps_s, f, nullptr);
    for (int a = 0; a < D; ++a)
      for (int c = 0; c < D; ++c)
        sigma[a * 3 + c] += f[a] * (x0_[c][j] - x0_[c][p]) / (2.0 * cell_volume_);
  }
}

std::vector<double> Model::particle_stress(int p) const {
  if (p < 0 || static_cast<std::size_t>(p) >= n_particles())
    throw_invalid("particle", p, "0 <= p < n_particles");
  std::vector<double> sigma(9, 0.0);
  const bool sh = shear_on(), wa = p_.water_bonds;
  if (dim_ == 2) {
    if (sh && wa) stress_of<2, true, true>(p, sigma);
    else if (sh) stress_of<2, true, false>(p, sigma);
    else if (wa) stress_of<2, false, true>(p, sigma);
    else stress_of<2, false, false>(p, sigma);
  } else {
    if (sh && wa) stress_of<3, true, true>(p, sigma);
    else if (sh) stress_of<3, true, false>(p, sigma);
    else if (wa) stress_of<3, false, true>(p, sigma);
    else stress_of<3, false, false>(p, sigma);
  }
  return sigma;
}

std::size_t Model::count_broken_springs() const {
  return std::count_if(bonds_.state.begin(), bonds_.state.end(),
                       [](std::uint8_t s) { return !(s & kSpringIntact); });
}

std::size_t Model::count_failed_water_bonds() const {
  if (!p_.water_bonds) return 0;
  return std::count_if(bonds_.state.begin(), bonds_.state.end(),
                       [](std::uint8_t s) { return !(s & kWaterIntact); });
}

std::size_t Model::bytes() const {
  std::size_t b = bonds_.bytes() + restraints_.bytes() + eps_.size() * 8 + work_.size() * 8 +
                  (restraint_order_.size() + restraint_block_.size()) * 4 +
                  strain_op_.bytes() + events_.size() * sizeof(Event);
  for (int c = 0; c < 3; ++c) b += (x0_[c].size() + x_[c].size() + v_[c].size()) * 8;
  return b;
}

std::string Model::laws() const {
  std::string s = "normal";
  if (shear_on()) s += "+shear";
  if (p_.water_bonds) s += "+water";
  if (p_.spring_failure) s += "+failure";
  if (restraints_.size()) s += "+restraint";
  return s;
}

}  // namespace dlsm
