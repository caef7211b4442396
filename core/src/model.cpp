#include "dlsm/model.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <sstream>

#include "dlsm/errors.hpp"
#include "gather_sweep.hpp"
#include "parallel.hpp"
#include "scatter_sweep.hpp"

namespace dlsm {

using namespace detail_;

namespace {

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
  // One ring of bond quantities per thread (gather sweep).
  rings_.assign(gather_on_ ? n : 0, std::vector<double>(gather_.ring_size(ring_width()), 0.0));
}

void Model::prepare_sweep() {
  // The gather sweep where its plan fits the lattice; the scatter sweep needs the bond forces of
  // the step, the gather keeps its own. With shear in 3D each thread's ring holds 3 doubles per
  // bond over about 2 x-y layers, and the gather pays only while that ring stays small: 1.04-1.08x
  // the scatter on the 50^3 bench cube (0.9 MB ring), 1.00x on a 24 x 24 x 200 bar (0.2 MB),
  // 0.98-0.99x on a 100 x 100 x 12 slab (3.5 MB). So there, the gather only up to kMaxShearRing.
  constexpr std::size_t kMaxShearRing = std::size_t(1) << 20;  // bytes per thread
  gather_on_ = GatherPlan::fits(bonds_);
  if (gather_on_) gather_ = GatherPlan(bonds_);
  if (gather_on_ && shear_on() && dim_ == 3 && gather_.ring_size(ring_width()) * 8 > kMaxShearRing) {
    gather_on_ = false;
    gather_ = GatherPlan();
  }
  work_.assign(gather_on_ ? 0 : n_particles() * dim_, 0.0);
  // Restraints by particle, cut at the sweep blocks: each block applies its own after its forces.
  const int nb = bonds_.n_blocks();
  restraint_order_.resize(restraints_.size());
  std::iota(restraint_order_.begin(), restraint_order_.end(), 0);
  std::stable_sort(restraint_order_.begin(), restraint_order_.end(), [&](int a, int b) {
    return restraints_.particle[a] < restraints_.particle[b];
  });
  // Lane groups of restraints (each particle has at most one: Restraints::validate).
  const auto& rp = restraints_.particle;
  const int nq = static_cast<int>(restraints_.size());
  restraint_lane_.assign(nq, 0);
  constexpr int kLanes = lanes::kLanes;
  for (int q = 0; q + kLanes <= nq; ++q) {
    const int r0 = restraint_order_[q];
    bool same = true;
    for (int t = 1; t < kLanes && same; ++t) {
      const int r = restraint_order_[q + t];
      same = r == r0 + t && rp[r] == rp[r0] + t && restraints_.mask[r] == restraints_.mask[r0];
    }
    restraint_lane_[q] = same;
  }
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

template <int D>
inline void Model::restrain(int q, const double* const* x, double a2, double* const* v) {
  // Restraint spring q (restraint_order_[q]) on its particle's velocity; slip moves its anchor.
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

template <int D>
inline bool Model::restrain_four(int q, const double* const* x, double a2, double* const* v) {
  // restrain<D> of restraints q .. q + 3 (restraint_lane_[q]) as lanes, the same operations lane
  // by lane; false, with nothing written, if any of them slips (then restrain<D> runs them).
  using lanes::load;
  const int r = restraint_order_[q], p = restraints_.particle[r];
  const std::uint8_t mask = restraints_.mask[r];
  const Lanes kr = load(restraints_.stiffness.data() + r), cap = load(restraints_.capacity.data() + r);
  Lanes fr[D], f2 = {0.0, 0.0, 0.0, 0.0};
  for (int c = 0; c < D; ++c) {
    fr[c] = Lanes{0.0, 0.0, 0.0, 0.0};
    if (!(mask >> c & 1)) continue;
    const Lanes du = load(x[c] + p) - load(x0_[c].data() + p) - load(restraints_.anchor[c].data() + r);
    fr[c] = -kr * du;
    f2 += fr[c] * fr[c];
  }
  const Mask slip = f2 > cap * cap;
  if (slip[0] | slip[1] | slip[2] | slip[3]) return false;
  for (int c = 0; c < D; ++c) {
    const Lanes vn = load(v[c] + p) + a2 * fr[c];
    std::memcpy(v[c] + p, &vn, sizeof vn);
  }
  return true;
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
  for (int c = 0; c < D; ++c) { v[c] = v_[c].data(); x[c] = x_[c].data(); }
  thread_ids_.assign(bonds_.n_blocks(), -1);
  if (gather_on_) {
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
  sweep_forces<D, Shear, Water, Check>(w, bonds_, threads_, eps_s, f, &pending_, &thread_ids_,
                                       [&](int k, int) {
    const int lo = k * B, hi = std::min(n, (k + 1) * B);
    for (int c = 0; c < D; ++c)
      for (int i = lo; i < hi; ++i) v[c][i] = a1 * v[c][i] + a2 * f[c][i];
    for (int q = restraint_block_[k]; q < restraint_block_[k + 1]; ++q) restrain<D>(q, x, a2, v);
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
  if (gather_on_) {
    struct Store {
      double* const* f;
      void one(int p, const double* fs) { for (int c = 0; c < D; ++c) f[c][p] = fs[c]; }
      void four(int p, const Lanes* fs) {
        for (int c = 0; c < D; ++c) std::memcpy(f[c] + p, &fs[c], sizeof fs[c]);
      }
    };
    std::vector<std::vector<double>> rings(threads_,
                                           std::vector<double>(gather_.ring_size(ring_width()), 0.0));
    gather_sweep<D, Shear, Water, false>(w, bonds_, gather_, rings, threads_, eps_s, nullptr,
                                         [&](int) { return Store{fp}; }, [](int, int, int) {});
    return;
  }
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
                  (restraint_order_.size() + restraint_block_.size()) * 4 + restraint_lane_.size() +
                  strain_op_.bytes() + events_.size() * sizeof(Event) + gather_.bytes();
  for (const auto& r : rings_) b += r.size() * 8;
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
