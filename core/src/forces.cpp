// Forces at given positions without stepping: the tests' compute_forces and the stiffness
// probe of the stable step. The same sweeps and bond law as the step, with no failure checks.
#include <cstring>

#include "dispatch.hpp"
#include "dlsm/model.hpp"
#include "gather_sweep.hpp"
#include "restraint_law.hpp"
#include "scatter_sweep.hpp"

namespace dlsm {

using namespace detail_;

template <int D>
View<D> Model::view(const std::vector<double>* x, const std::vector<double>& eps) const {
  View<D> w;
  for (int c = 0; c < D; ++c) { w.x[c] = x[c].data(); w.x0[c] = x0_[c].data(); }
  w.l0 = bonds_.l0.data(); w.state = bonds_.state.data(); w.eps = eps.data();
  w.kn = p_.k_n; w.ks = p_.k_s; w.air_entry = p_.air_entry_strain; w.kappa = p_.weak_factor;
  w.fail = p_.failure_strain; w.spring_failure = laws_.failure;
  w.particle_eps_s = particle_eps_s_.empty() ? nullptr : particle_eps_s_.data();
  w.air_entry_of = bond_air_entry_.empty() ? nullptr : bond_air_entry_.data();
  w.particle_suction = particle_suction_.empty() ? nullptr : particle_suction_.data();
  w.u_max = const_cast<double*>(u_max_.data());  // written only by the stepping sweep (Check)
  w.soft_start = laws_.softening ? p_.failure_strain : 0.0;
  w.soft_end = laws_.softening ? p_.softening_strain : 0.0;
  return w;
}
template View<2> Model::view<2>(const std::vector<double>*, const std::vector<double>&) const;
template View<3> Model::view<3>(const std::vector<double>*, const std::vector<double>&) const;

template <int D, bool Shear, bool Water, bool Soft>
void Model::force_kernel(const std::vector<double>* x, double eps_s, std::vector<double>* f) const {
  std::vector<double> eps;
  if (Shear) strain_op_.compute(x, bonds_, eps, threads_);
  View<D> w = view<D>(x, eps);
  w.air_entry = 0; w.kappa = 1; w.fail = 0; w.spring_failure = false;
  const std::size_t n = n_particles();
  double* fp[D];
  for (int c = 0; c < D; ++c) { f[c].assign(n, 0.0); fp[c] = f[c].data(); }
  if constexpr (!Soft) if (gather_on_) {  // the softening law runs the scatter sweep only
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
  sweep_forces<D, Shear, Water, false, Soft>(w, bonds_, threads_, eps_s, fp, nullptr, nullptr,
                                             [](int, int) {});
}

void Model::forces_at(const std::vector<double>* x, double eps_s, bool water,
                      std::vector<double>* f) const {
  Laws laws = laws_;
  laws.water = water;
  laws.failure = false;
  dispatch(laws, [&](auto d, auto shear, auto wa, auto, auto soft) {
    force_kernel<decltype(d)::value, decltype(shear)::value, decltype(wa)::value,
                 decltype(soft)::value>(x, eps_s, f);
  });
}

void Model::restraint_forces(const std::vector<double>* x, std::vector<double>* f) const {
  dispatch_dim(laws_.dim, [&](auto d) {
    constexpr int D = decltype(d)::value;
    const double* xp[D];
    for (int c = 0; c < D; ++c) xp[c] = x[c].data();
    for (std::size_t r = 0; r < restraints_.size(); ++r) {
      const int p = restraints_.particle[r];
      double du[D], fr[D];
      restraint_trial<D>(restraints_, static_cast<int>(r), p, xp, x0_, du, fr);
      for (int c = 0; c < D; ++c)
        if (restraints_.mask[r] >> c & 1) f[c][p] += fr[c];  // f - k du
    }
  });
}

void Model::compute_forces(std::vector<double>* f) const {
  forces_at(x_, shrinkage_strain(), laws_.water, f);
  restraint_forces(x_, f);
}

}  // namespace dlsm
