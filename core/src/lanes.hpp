// Lanes: kLanes doubles processed as one vector (GCC/Clang vector extension; AVX where the build
// allows it). Element-wise IEEE operations, so lane l gives the bits of the scalar code on
// element l.
#pragma once
#include <cmath>
#include <cstring>

#ifdef __AVX__
#include <immintrin.h>
#endif

namespace dlsm::lanes {

constexpr int kLanes = 4;
using Lanes = double __attribute__((vector_size(kLanes * sizeof(double))));
using Mask = long long __attribute__((vector_size(kLanes * sizeof(long long))));  ///< -1 true, 0 false

inline Lanes load(const double* a) {
  Lanes v;
  std::memcpy(&v, a, sizeof v);  // unaligned contiguous load
  return v;
}

/// Square root of each lane, exactly rounded (one packed instruction with AVX).
inline Lanes sqrt_lanes(Lanes a) {
#ifdef __AVX__
  static_assert(kLanes == 4, "the AVX form takes four doubles");
  return reinterpret_cast<Lanes>(_mm256_sqrt_pd(reinterpret_cast<__m256d>(a)));
#else
  for (int l = 0; l < kLanes; ++l) a[l] = std::sqrt(a[l]);
  return a;
#endif
}

}  // namespace dlsm::lanes
