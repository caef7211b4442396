// Lanes: kLanes doubles processed as one vector (GCC/Clang vector extension; AVX where the build
// allows it). Element-wise IEEE operations, so lane l gives the bits of the scalar code on
// element l.
#pragma once
#include <cstring>

namespace dlsm::lanes {

constexpr int kLanes = 4;
using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));

inline Lanes load(const double* a) {
  Lanes v;
  std::memcpy(&v, a, sizeof v);  // unaligned contiguous load
  return v;
}

}  // namespace dlsm::lanes
