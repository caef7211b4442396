// The restraint spring of the base and mould walls (restraint.hpp), written once: the
// integrator (scalar and four lanes), the static forces and the elastic energy all use it.
#pragma once
#include <cmath>
#include <cstdint>
#include <type_traits>
#include <vector>

#include "dlsm/restraint.hpp"
#include "lanes.hpp"

namespace dlsm::detail_ {

template <class T>
inline T load_as(const double* a) {
  if constexpr (std::is_same_v<T, double>) return *a;
  else return lanes::load(a);
}

/// Elastic trial force of restraint r on its particle p: du = x - x0 - anchor and fr = -k du on
/// the masked components (zero on the others); returns |fr|^2. T is double, or Lanes for four
/// consecutive restraints with one mask (the same operations, so the same bits lane by lane).
template <int D, class T>
inline T restraint_trial(const Restraints& rs, int r, int p, const double* const* x,
                         const std::vector<double>* x0, T* du, T* fr) {
  const T k = load_as<T>(rs.stiffness.data() + r);
  const std::uint8_t mask = rs.mask[r];
  T f2{};
  for (int c = 0; c < D; ++c) {
    du[c] = T{};
    fr[c] = T{};
    if (!(mask >> c & 1)) continue;
    du[c] = load_as<T>(x[c] + p) - load_as<T>(x0[c].data() + p) - load_as<T>(rs.anchor[c].data() + r);
    fr[c] = -k * du[c];
    f2 += fr[c] * fr[c];
  }
  return f2;
}

/// Whether the trial force exceeds the slip capacity (per lane for Lanes).
template <class T>
inline auto restraint_slips(const Restraints& rs, int r, const T& f2) {
  const T cap = load_as<T>(rs.capacity.data() + r);
  return f2 > cap * cap;
}

/// Slip: the return mapping onto |fr| = capacity, the anchor sliding by the excess.
template <int D>
inline void restraint_slip(Restraints& rs, int r, double f2, const double* du, double* fr) {
  const double scale = rs.capacity[r] / std::sqrt(f2);
  for (int c = 0; c < D; ++c) {
    rs.anchor[c][r] += du[c] * (1.0 - scale);
    fr[c] *= scale;
  }
}

/// e plus the elastic energy of a restraint spring, 1/2 k du^2 per masked component [J], added
/// component by component.
template <int D>
inline double add_restraint_energy(const Restraints& rs, int r, const double* du, double e) {
  for (int c = 0; c < D; ++c)
    if (rs.mask[r] >> c & 1) e += 0.5 * rs.stiffness[r] * du[c] * du[c];
  return e;
}

}  // namespace dlsm::detail_
