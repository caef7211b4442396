// Diagnostics of the state: energies, the virial stress of a particle, counts of failed bonds.
// They read the state only, deterministically for any thread count.
#include <algorithm>
#include <cmath>

#include "dispatch.hpp"
#include "dlsm/errors.hpp"
#include "dlsm/model.hpp"
#include "bond_law.hpp"
#include "parallel.hpp"
#include "restraint_law.hpp"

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

}  // namespace

double Model::kinetic_energy() const {
  return block_sum(n_particles(), threads_, [&](std::size_t p) {
    double s = 0.0;
    for (int c = 0; c < laws_.dim; ++c) s += v_[c][p] * v_[c][p];
    return 0.5 * mass_ * s;
  });
}

double Model::elastic_energy() const {
  const BondNetwork& bn = bonds_;
  const int D = laws_.dim;
  // Normal springs, 1/2 k_n u_n^2 (eq 8); a broken one only in compression.
  double e = block_sum(n_bonds(), threads_, [&](std::size_t b) {
    double r2 = 0.0;
    for (int c = 0; c < D; ++c) {
      const double dx = x_[c][bn.j[b]] - x_[c][bn.i[b]];
      r2 += dx * dx;
    }
    const double un = std::sqrt(r2) - bn.l0[b];
    const bool intact = bn.state[b] & kSpringIntact;
    if (laws_.softening && intact && un > 0.0) {
      // A softening spring on its secant at the largest elongation reached: F u / 2.
      const double L = bn.l0[b], m = std::max(u_max_[b], un);
      return 0.5 * un * softening_tension(p_.k_n, p_.failure_strain * L, p_.softening_strain * L, un, m);
    }
    return (intact || un < 0.0) ? 0.5 * p_.k_n * un * un : 0.0;
  });
  // DLSM shear springs, 1/2 k_s |u_s|^2: u_s as the force law forms it (bond_law.hpp,
  // shear_direction: t - sn X = 2 u_s from eps_o + eps_q = 2 eps_b), so 1/8 k_s |t - sn X|^2.
  if (laws_.shear) {
    std::vector<double> eps;
    strain_op_.compute(x_, bn, eps, threads_);
    dispatch_dim(D, [&](auto d) {
      constexpr int Dc = decltype(d)::value, S = sym_size(Dc);
      e += block_sum(n_bonds(), threads_, [&](std::size_t b) {
        if (!(bn.state[b] & kSpringIntact)) return 0.0;
        double e2[S], X[Dc], t[Dc], us2 = 0.0;
        for (int k = 0; k < S; ++k) e2[k] = eps[bn.i[b] * S + k] + eps[bn.j[b] * S + k];
        for (int c = 0; c < Dc; ++c) X[c] = x0_[c][bn.j[b]] - x0_[c][bn.i[b]];
        const double sn = strain_along<Dc>(e2, X, bn.l0[b], t);
        for (int c = 0; c < Dc; ++c) us2 += (t[c] - sn * X[c]) * (t[c] - sn * X[c]);
        return 0.125 * p_.k_s * us2;
      });
    });
  }
  // Restraint springs, in restraint order.
  dispatch_dim(D, [&](auto d) {
    constexpr int Dc = decltype(d)::value;
    const double* xp[Dc];
    for (int c = 0; c < Dc; ++c) xp[c] = x_[c].data();
    for (std::size_t r = 0; r < restraints_.size(); ++r) {
      double du[Dc], fr[Dc];
      const int q = static_cast<int>(r);
      restraint_trial<Dc>(restraints_, q, restraints_.particle[r], xp, x0_, du, fr);
      e = add_restraint_energy<Dc>(restraints_, q, du, e);
    }
  });
  return e;
}

double Model::dissipated_energy() const {
  if (!laws_.softening) return 0.0;
  const BondNetwork& bn = bonds_;
  return block_sum(n_bonds(), threads_, [&](std::size_t b) {
    const double L = bn.l0[b];
    return softening_dissipation(p_.k_n, p_.failure_strain * L, p_.softening_strain * L, u_max_[b]);
  });
}

template <int D, bool Shear, bool Water, bool Soft>
void Model::stress_of(int p, std::vector<double>& sigma) const {
  // The engine's own bond force law (bond_force), bond by bond, so the patch tests check it.
  std::vector<double> eps;
  if (Shear) strain_op_.compute(x_, bonds_, eps, threads_);
  const View<D> w = view<D>(x_, eps);
  const double eps_s = shrinkage_strain();
  for (int k = bonds_.row[p]; k < bonds_.row[p + 1]; ++k) {
    const int j = bonds_.nbr[k];
    double f[D];  // force on p from this bond
    bond_force<D, Shear, Water, false, Soft>(w, p, j, bonds_.bond[k], eps_s, f, nullptr);
    for (int a = 0; a < D; ++a)
      for (int c = 0; c < D; ++c)
        sigma[a * 3 + c] += f[a] * (x0_[c][j] - x0_[c][p]) / (2.0 * cell_volume_);
  }
}

std::vector<double> Model::particle_stress(int p) const {
  if (p < 0 || static_cast<std::size_t>(p) >= n_particles())
    throw_invalid("particle", p, "0 <= p < n_particles");
  std::vector<double> sigma(9, 0.0);
  Laws laws = laws_;
  laws.failure = false;
  dispatch(laws, [&](auto d, auto shear, auto water, auto, auto soft) {
    stress_of<decltype(d)::value, decltype(shear)::value, decltype(water)::value,
              decltype(soft)::value>(p, sigma);
  });
  return sigma;
}

std::size_t Model::count_broken_springs() const {
  return std::count_if(bonds_.state.begin(), bonds_.state.end(),
                       [](std::uint8_t s) { return !(s & kSpringIntact); });
}

std::size_t Model::count_failed_water_bonds() const {
  if (!laws_.water) return 0;
  return std::count_if(bonds_.state.begin(), bonds_.state.end(),
                       [](std::uint8_t s) { return !(s & kWaterIntact); });
}

}  // namespace dlsm
