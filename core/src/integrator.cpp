// The explicit step: central differences (paper eq 4) with mass-proportional damping, the
// restraint springs applied as each particle's force is final, and the health check.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <sstream>

#include "dispatch.hpp"
#include "dlsm/errors.hpp"
#include "dlsm/model.hpp"
#include "gather_sweep.hpp"
#include "restraint_law.hpp"
#include "scatter_sweep.hpp"

namespace dlsm {

using namespace detail_;

template <int D>
inline void Model::restrain(int q, const double* const* x, double a2, double* const* v) {
  // Restraint spring q (restraint_order_[q]) on its particle's velocity; slip moves its anchor.
  const int r = restraint_order_[q], p = restraints_.particle[r];
  double du[D], fr[D];
  const double f2 = restraint_trial<D>(restraints_, r, p, x, x0_, du, fr);
  if (restraint_slips(restraints_, r, f2)) restraint_slip<D>(restraints_, r, f2, du, fr);
  for (int c = 0; c < D; ++c) v[c][p] += a2 * fr[c];
}

template <int D>
inline bool Model::restrain_four(int q, const double* const* x, double a2, double* const* v) {
  // restrain<D> of restraints q .. q + 3 (restraint_lane_[q]) as lanes; false, with nothing
  // written, if any of them slips (then restrain<D> runs them).
  const int r = restraint_order_[q], p = restraints_.particle[r];
  Lanes du[D], fr[D];
  const Lanes f2 = restraint_trial<D>(restraints_, r, p, x, x0_, du, fr);
  const auto slip = restraint_slips(restraints_, r, f2);
  if (slip[0] | slip[1] | slip[2] | slip[3]) return false;
  for (int c = 0; c < D; ++c) {
    const Lanes vn = lanes::load(v[c] + p) + a2 * fr[c];
    std::memcpy(v[c] + p, &vn, sizeof vn);
  }
  return true;
}

template <int D, bool Shear, bool Water, bool Check, bool Soft>
void Model::step_kernel(double eps_s) {
  const View<D> w = view<D>(x_, eps_);
  const int n = static_cast<int>(n_particles()), B = bonds_.block;
  const double dt = p_.dt, ch = 0.5 * p_.damping * dt;
  // Eq 4 with mass-proportional damping c averaged over the step:
  // v+ = ((1 - c dt/2) v- + dt f / m) / (1 + c dt/2), stable for any c >= 0.
  const double a1 = (1.0 - ch) / (1.0 + ch), a2 = dt / (mass_ * (1.0 + ch));
  double* v[D];
  double* x[D];
  for (int c = 0; c < D; ++c) { v[c] = v_[c].data(); x[c] = x_[c].data(); }
  thread_ids_.assign(bonds_.n_blocks(), -1);
  if constexpr (!Soft) if (gather_on_) {  // the softening law runs the scatter sweep only
    // Bond pass + gather: a particle's force is final after its gather, so its velocity and its
    // restraint springs follow at once; positions move once every thread has gathered.
    const auto& rp = restraints_.particle;
    const int n_restraints = static_cast<int>(restraint_order_.size());
    struct Sink {
      Model* m; double* const* v; double* const* x; double a1, a2; int q, nq;
      const std::vector<std::int32_t>* rp;
      void restraints_of(int p) {
        while (q < nq && (*rp)[m->restraint_order_[q]] == p) m->restrain<D>(q++, x, a2, v);
      }
      void one(int p, const double* f) {
        for (int c = 0; c < D; ++c) v[c][p] = a1 * v[c][p] + a2 * f[c];
        restraints_of(p);
      }
      void four(int p, const Lanes* f) {
        for (int c = 0; c < D; ++c) {
          const Lanes vn = a1 * lanes::load(v[c] + p) + a2 * f[c];
          std::memcpy(v[c] + p, &vn, sizeof vn);
        }
        if (q < nq && m->restraint_lane_[q] && (*rp)[m->restraint_order_[q]] == p &&
            m->restrain_four<D>(q, x, a2, v)) {
          q += kL;
          return;
        }
        for (int t = 0; t < kL; ++t) restraints_of(p + t);
      }
    };
    const auto first_restraint = [&](int lo) {
      // restraint_order_ is sorted by particle: the first restraint of a particle >= lo.
      const auto& order = restraint_order_;
      return static_cast<int>(
          std::partition_point(order.begin(), order.end(), [&](int r) { return rp[r] < lo; }) -
          order.begin());
    };
    gather_sweep<D, Shear, Water, Check>(
        w, bonds_, gather_, rings_, threads_, eps_s,
        &pending_,
        [&](int lo) { return Sink{this, v, x, a1, a2, first_restraint(lo), n_restraints, &rp}; },
        [&](int t, int lo, int hi) {
          for (int c = 0; c < D; ++c)
            for (int i = lo; i < hi; ++i) x[c][i] += dt * v[c][i];
          for (int k = (lo + B - 1) / B; k * B < hi; ++k) thread_ids_[k] = t;
        });
    return;
  }
  double* f[D];
  for (int c = 0; c < D; ++c) f[c] = work_.data() + std::size_t(c) * n;
  // A block's forces are final once every bond touching it is swept: then its velocities, its
  // restraint springs and its positions (no later bond reads them this step).
  sweep_forces<D, Shear, Water, Check, Soft>(w, bonds_, threads_, eps_s, f, &pending_,
                                             &thread_ids_, [&](int k, int) {
    const int lo = k * B, hi = std::min(n, (k + 1) * B);
    for (int c = 0; c < D; ++c)
      for (int i = lo; i < hi; ++i) v[c][i] = a1 * v[c][i] + a2 * f[c][i];
    for (int q = restraint_block_[k]; q < restraint_block_[k + 1]; ++q) restrain<D>(q, x, a2, v);
    for (int c = 0; c < D; ++c)
      for (int i = lo; i < hi; ++i) x[c][i] += dt * v[c][i];
  });
}

void Model::one_step() {
  if (moisture_) advance_moisture();
  if (suction_curve_ && !moisture_) update_suction();
  const double eps_s = shrinkage_strain();
  if (laws_.shear) strain_op_.compute(x_, bonds_, eps_, threads_);
  dispatch(laws_, [&](auto d, auto shear, auto water, auto check, auto soft) {
    step_kernel<decltype(d)::value, decltype(shear)::value, decltype(water)::value,
                decltype(check)::value, decltype(soft)::value>(eps_s);
  });
  const std::size_t n_events = events_.size();
  if (laws_.check()) apply_failures();
  if (moisture_ && moisture_->parameters().crack_faces) expose_crack_faces(n_events);
  hold_drying(n_events);
  ++step_;
}

void Model::check_velocities(const std::vector<double>* v) const {
  const double limit = 0.25 * spacing_ / p_.dt;  // a quarter spacing per step is runaway
  for (int c = 0; c < laws_.dim; ++c)
    for (std::size_t i = 0; i < v[c].size(); ++i) {
      const double vi = v[c][i];
      if (!(std::abs(vi) < limit)) {
        std::ostringstream os;
        os << "numerical instability at step " << step_ << ": particle " << i
           << (vi != vi ? " has a NaN velocity" : " moves more than d/4 per step")
           << " (|v| = " << std::abs(vi) << " m/s, ModelParameters.dt = " << p_.dt
           << " s); lower ModelParameters.dt_safety or check the stiffness contrast";
        throw NumericalInstability(os.str());
      }
    }
}

void Model::advance(std::int64_t n) {
  if (n < 0) throw_invalid("Model.advance: steps", n, ">= 0");
  for (std::int64_t s = 0; s < n; ++s) {
    one_step();
    if ((step_ & 63) == 0 || s + 1 == n) check_velocities(v_);
  }
}

}  // namespace dlsm
