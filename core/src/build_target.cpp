#include "dlsm/build_target.hpp"

namespace dlsm {

std::string build_target() {
  // Compiled with the engine's own flags (core/CMakeLists.txt), so the macros below describe
  // the code that computes the results.
  std::string s;
#if defined(__clang__)
  s = "clang " __clang_version__;
#elif defined(__GNUC__)
  s = "gcc " + std::to_string(__GNUC__) + "." + std::to_string(__GNUC_MINOR__) + "." +
      std::to_string(__GNUC_PATCHLEVEL__);
#else
  s = "unknown compiler";
#endif
  s += ";";
#if defined(__x86_64__)
  s += " x86-64";
#elif defined(__aarch64__)
  s += " aarch64";
#endif
#ifdef __SSE2__
  s += " sse2";
#endif
#ifdef __AVX__
  s += " avx";
#endif
#ifdef __AVX2__
  s += " avx2";
#endif
#ifdef __FMA__
  s += " fma";
#endif
#ifdef __AVX512F__
  s += " avx512f";
#endif
  return s;
}

}  // namespace dlsm
