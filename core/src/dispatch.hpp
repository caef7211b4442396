// The one switch from a model's runtime laws to a compiled kernel: each law is compiled in only
// where a scene uses it, so a scene pays for none it does not run.
#pragma once
#include <type_traits>

#include "dlsm/model.hpp"

namespace dlsm::detail_ {

/// Calls kernel(Dim) with Dim = std::integral_constant<int, dim>.
template <class Kernel>
void dispatch_dim(int dim, Kernel&& kernel) {
  if (dim == 2) kernel(std::integral_constant<int, 2>{});
  else kernel(std::integral_constant<int, 3>{});
}

/// Calls kernel(Dim, Shear, Water, Check, Soft) with std::integral_constant arguments for the
/// laws of `laws`. Water implies Check: air entry is a failure check. Kernels that never check
/// (forces, stress) ignore Check. Soft: the softening failure law (laws.softening); the
/// brittle kernels (Soft false) are the ones there were before it, unchanged.
template <class Kernel>
void dispatch(const Laws& laws, Kernel&& kernel) {
  using T = std::true_type;
  using F = std::false_type;
  const auto on_soft = [&](auto dim, auto shear, auto water, auto check) {
    if (laws.softening) kernel(dim, shear, water, check, T{});
    else kernel(dim, shear, water, check, F{});
  };
  const auto on_laws = [&](auto dim, auto shear) {
    if (laws.water) on_soft(dim, shear, T{}, T{});
    else if (laws.check()) on_soft(dim, shear, F{}, T{});
    else on_soft(dim, shear, F{}, F{});
  };
  const auto on_dim = [&](auto dim) {
    if (laws.shear) on_laws(dim, T{});
    else on_laws(dim, F{});
  };
  dispatch_dim(laws.dim, on_dim);
}

}  // namespace dlsm::detail_
