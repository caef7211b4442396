// The float32 step (ModelParameters.precision = float32): the float64 step of integrator.cpp
// with its state and bond law in single precision, in displacement form (bond_law_single.hpp).
//
// What float32 would lose, and what is done about it:
// - the reference positions x0 stay in double (a float32 coordinate of a 0.3 m plate is good to
//   3e-8 m only); bonds and the local strain read float32 reference vectors X = x0_j - x0_i,
//   computed in double and rounded once;
// - the displacement's running sum: u += dt v adds about 1e-12 m a step to u ~ 1e-4 m, below
//   float32's resolution there (7e-12 m), so each update is a compensated (Kahan) sum in float32
//   whose lost part u_lo is carried to the next step (u + u_lo is the sum);
// - kept in double: the restraint anchors (slip moves them by tiny amounts), A^-1 of the local
//   strain (rounded at each use), the energies and stresses (computed from the double state that
//   advance() leaves in Model::position / velocity); computed in double and rounded once: the
//   drying law eps_s(t) (each step) and the step's coefficients.
// The sweep is the fixed-block scatter sweep (scatter_sweep.hpp: sweep_blocks), so the sums
// have one order for any thread count: bitwise the same result on any number of threads.
#include <algorithm>
#include <cmath>

#include "bond_law_single.hpp"
#include "dispatch.hpp"
#include "dlsm/model.hpp"
#include "scatter_sweep.hpp"
#include "strain_inverse.hpp"

namespace dlsm {

using namespace detail_;

namespace {

/// Local strain of every particle in float32 (local_strain.hpp's definition):
/// eps_p = sym(H A_p^-1), H = sum_j (u_j - u_p) X_pj^T over p's intact bonds in CSR order, with
/// X_pj = +X_b where p is the bond's lower end, -X_b where it is the upper (negation is exact).
template <int D>
void single_strain(const std::vector<float>* u, const std::vector<float>* Xb, const BondNetwork& bn,
                   const std::vector<double>& ainv, std::vector<float>& eps, int threads) {
  constexpr int S = sym_size(D);
  const int n = static_cast<int>(bn.n_particles());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int p = 0; p < n; ++p) {
    float H[D][D] = {};
    for (int k = bn.row[p]; k < bn.row[p + 1]; ++k) {
      const int b = bn.bond[k];
      if (!(bn.state[b] & kSpringIntact)) continue;
      const int j = bn.nbr[k];
      const float sign = bn.i[b] == p ? 1.0f : -1.0f;
      float X[D], du[D];
      for (int c = 0; c < D; ++c) { X[c] = sign * Xb[c][b]; du[c] = u[c][j] - u[c][p]; }
      for (int a = 0; a < D; ++a)
        for (int c = 0; c < D; ++c) H[a][c] += du[a] * X[c];
    }
    strain_from_sum<D>(H, ainv.data() + std::size_t(p) * S, eps.data() + std::size_t(p) * S);
  }
}

/// force_block (scatter_sweep.hpp) in float32: the bonds of block [lo, hi) (Cross: those
/// leaving it for the next block), each once, +fb on its lower end, -fb on its upper.
template <int D, bool Shear, bool Water, bool Check, bool Cross>
void single_force_block(const SingleView<D>& wr, const BondNetwork& bn, int lo, int hi,
                        float eps_s, float* const* fv, Pending* pend) {
  const SingleView<D> w = wr;
  float* __restrict f[D];
  for (int c = 0; c < D; ++c) f[c] = fv[c];
  if (!Cross)
    for (int c = 0; c < D; ++c) std::fill(f[c] + lo, f[c] + hi, 0.0f);
  constexpr int S = sym_size(D);
  const std::int32_t *up = bn.up.data(), *split = bn.split.data(), *jj = bn.j.data();
  for (int i = Cross ? std::max(lo, hi - bn.reach) : lo; i < hi; ++i) {
    if (Cross && split[i] == up[i + 1]) continue;  // no bond of i leaves the block
    float fi[D], ui[D];
    for (int c = 0; c < D; ++c) { fi[c] = f[c][i]; ui[c] = w.u[c][i]; }
    const float* ei = Shear ? w.eps + std::size_t(i) * S : nullptr;
    for (int b = Cross ? split[i] : up[i], b_end = Cross ? up[i + 1] : split[i]; b < b_end; ++b) {
      const int j = jj[b];
      float fb[D];
      single_bond_force<D, Shear, Water, Check>(w, ui, ei, j, b, eps_s, fb, pend);
      for (int c = 0; c < D; ++c) { fi[c] += fb[c]; f[c][j] -= fb[c]; }
    }
    for (int c = 0; c < D; ++c) f[c][i] = fi[c];
  }
}

/// Every bond force into f with the fixed-block order of sweep_blocks; done(k, tid) per block.
template <int D, bool Shear, bool Water, bool Check, class Done>
void single_sweep(const SingleView<D>& w, const BondNetwork& bn, int threads, float eps_s,
                  float* const* f, std::vector<Pending>* pending, std::vector<int>* ids,
                  Done&& done) {
  const int n = static_cast<int>(bn.n_particles()), B = bn.block;
  auto pend = [&](int tid) { return pending ? &(*pending)[tid] : nullptr; };
  sweep_blocks(
      bn, threads,
      [&](int k, int tid) {
        if (ids) (*ids)[k] = tid;
        single_force_block<D, Shear, Water, Check, false>(w, bn, k * B, std::min(n, (k + 1) * B),
                                                          eps_s, f, pend(tid));
      },
      [&](int k, int tid) {
        single_force_block<D, Shear, Water, Check, true>(w, bn, k * B, (k + 1) * B, eps_s, f,
                                                         pend(tid));
      },
      done);
}

}  // namespace

template <int D>
SingleView<D> Model::single_view(const std::vector<float>* u, const std::vector<float>& eps) const {
  SingleView<D> w;
  for (int c = 0; c < D; ++c) { w.u[c] = u[c].data(); w.X[c] = single_.X[c].data(); }
  w.l0 = single_.l0.data(); w.state = bonds_.state.data(); w.eps = eps.data();
  w.kn = float(p_.k_n); w.hks = float(0.5 * p_.k_s); w.air_entry = float(p_.air_entry_strain);
  w.kappa = float(p_.weak_factor); w.fail = float(p_.failure_strain);
  w.spring_failure = laws_.failure;
  return w;
}

void Model::prepare_single() {
  const int D = laws_.dim;
  const std::size_t n = n_particles(), m = n_bonds();
  for (int c = 0; c < D; ++c) {
    single_.u[c].assign(n, 0.0f);
    single_.u_lo[c].assign(n, 0.0f);
    single_.v[c].assign(n, 0.0f);
    single_.X[c].resize(m);
    for (std::size_t b = 0; b < m; ++b)
      single_.X[c][b] = float(x0_[c][bonds_.j[b]] - x0_[c][bonds_.i[b]]);
  }
  single_.l0.assign(bonds_.l0.begin(), bonds_.l0.end());
  single_.eps.assign(laws_.shear ? n * sym_size(D) : 0, 0.0f);
  single_.f.assign(n * D, 0.0f);
  single_.active = true;
}

void Model::load_single() {
  // Positions and velocities as the last store_single left them keep their float32 state
  // (with its compensation); a particle moved from outside (Python, a test) starts afresh.
  for (std::size_t i = 0; i < n_particles(); ++i) {
    bool same = true;
    for (int c = 0; c < laws_.dim; ++c)
      same = same && x_[c][i] == x0_[c][i] + (double(single_.u[c][i]) + double(single_.u_lo[c][i])) &&
             v_[c][i] == double(single_.v[c][i]);
    if (same) continue;
    for (int c = 0; c < laws_.dim; ++c) {
      const double u = x_[c][i] - x0_[c][i];
      single_.u[c][i] = float(u);
      single_.u_lo[c][i] = float(u - double(single_.u[c][i]));
      single_.v[c][i] = float(v_[c][i]);
    }
  }
}

void Model::store_single() {
  for (int c = 0; c < laws_.dim; ++c)
    for (std::size_t i = 0; i < n_particles(); ++i) {
      x_[c][i] = x0_[c][i] + (double(single_.u[c][i]) + double(single_.u_lo[c][i]));
      v_[c][i] = double(single_.v[c][i]);
    }
}

template <int D, bool Shear, bool Water, bool Check>
void Model::step_single(float eps_s) {
  if (Shear) single_strain<D>(single_.u, single_.X, bonds_, strain_op_.inverse(), single_.eps, threads_);
  const SingleView<D> w = single_view<D>(single_.u, single_.eps);
  const int n = static_cast<int>(n_particles()), B = bonds_.block;
  // integrator.cpp's coefficients, computed in double and rounded once.
  const double ch = 0.5 * p_.damping * p_.dt;
  const float a1 = float((1.0 - ch) / (1.0 + ch)), a2 = float(p_.dt / (mass_ * (1.0 + ch)));
  const float dt = float(p_.dt);
  float *u[D], *u_lo[D], *v[D], *f[D];
  for (int c = 0; c < D; ++c) {
    u[c] = single_.u[c].data(); u_lo[c] = single_.u_lo[c].data(); v[c] = single_.v[c].data();
    f[c] = single_.f.data() + std::size_t(c) * n;
  }
  thread_ids_.assign(bonds_.n_blocks(), -1);
  single_sweep<D, Shear, Water, Check>(w, bonds_, threads_, eps_s, f, &pending_, &thread_ids_,
                                       [&](int k, int) {
    const int lo = k * B, hi = std::min(n, (k + 1) * B);
    for (int c = 0; c < D; ++c)
      for (int i = lo; i < hi; ++i) v[c][i] = a1 * v[c][i] + a2 * f[c][i];  // eq 4
    for (int q = restraint_block_[k]; q < restraint_block_[k + 1]; ++q) {
      // restraint_law.hpp in float32: du = u - anchor on the masked components, fr = -k du,
      // and slip (the return mapping onto |fr| = capacity) moving the double anchor.
      const int r = restraint_order_[q], p = restraints_.particle[r];
      const float k_r = float(restraints_.stiffness[r]), cap = float(restraints_.capacity[r]);
      float du[D] = {}, fr[D] = {}, f2 = 0.0f;
      for (int c = 0; c < D; ++c) {
        if (!(restraints_.mask[r] >> c & 1)) continue;
        du[c] = u[c][p] - float(restraints_.anchor[c][r]);
        fr[c] = -k_r * du[c];
        f2 += fr[c] * fr[c];
      }
      if (f2 > cap * cap) {
        const float scale = cap / std::sqrt(f2);
        for (int c = 0; c < D; ++c) {
          restraints_.anchor[c][r] += double(du[c] * (1.0f - scale));
          fr[c] *= scale;
        }
      }
      for (int c = 0; c < D; ++c) v[c][p] += a2 * fr[c];
    }
    for (int c = 0; c < D; ++c)
      for (int i = lo; i < hi; ++i) {  // u += dt v, compensated (Kahan): u + u_lo is the sum
        const float y = dt * v[c][i] + u_lo[c][i], t = u[c][i] + y;
        u_lo[c][i] = y - (t - u[c][i]);  // what the rounding of t took from y
        u[c][i] = t;
      }
  });
}

void Model::advance_single(std::int64_t n) {
  if (n == 0) return;  // positions set from outside stay as they are, bit for bit
  load_single();
  try {
    for (std::int64_t s = 0; s < n; ++s) {
      const float eps_s = float(shrinkage_strain());
      dispatch(laws_, [&](auto d, auto shear, auto water, auto check, auto) {
        step_single<decltype(d)::value, decltype(shear)::value, decltype(water)::value,
                    decltype(check)::value>(eps_s);
      });
      const std::size_t n_events = events_.size();
      if (laws_.check()) apply_failures();
      hold_drying(n_events);
      ++step_;
      if ((step_ & 63) == 0 || s + 1 == n) check_velocities(single_.v);
    }
  } catch (...) {
    store_single();  // the state is left at the failing step, as in the float64 path
    throw;
  }
  store_single();
}

void Model::forces_single(std::vector<double>* f) const {
  // compute_forces in float32: the displacements of the current positions, rounded to float32,
  // through the step's own bond law and restraint law (no failure checks).
  const int D = laws_.dim;
  const std::size_t n = n_particles();
  std::vector<float> u[3], eps(laws_.shear ? n * sym_size(D) : 0), fs(n * D);
  for (int c = 0; c < D; ++c) {
    u[c].resize(n);
    for (std::size_t i = 0; i < n; ++i) u[c][i] = float(x_[c][i] - x0_[c][i]);
  }
  const float eps_s = float(shrinkage_strain());
  dispatch(laws_, [&](auto d, auto shear, auto water, auto, auto) {
    constexpr int Dc = decltype(d)::value;
    constexpr bool Shear = decltype(shear)::value, Water = decltype(water)::value;
    if (Shear) single_strain<Dc>(u, single_.X, bonds_, strain_op_.inverse(), eps, threads_);
    SingleView<Dc> w = single_view<Dc>(u, eps);
    float* fp[Dc];
    for (int c = 0; c < Dc; ++c) fp[c] = fs.data() + std::size_t(c) * n;
    single_sweep<Dc, Shear, Water, false>(w, bonds_, threads_, eps_s, fp, nullptr, nullptr,
                                          [](int, int) {});
    for (int c = 0; c < Dc; ++c) {
      f[c].resize(n);
      for (std::size_t i = 0; i < n; ++i) f[c][i] = double(fp[c][i]);
    }
    for (std::size_t r = 0; r < restraints_.size(); ++r) {
      const int p = restraints_.particle[r];
      for (int c = 0; c < Dc; ++c)
        if (restraints_.mask[r] >> c & 1)
          f[c][p] += double(-float(restraints_.stiffness[r]) *
                            (u[c][p] - float(restraints_.anchor[c][r])));
    }
  });
}

}  // namespace dlsm
