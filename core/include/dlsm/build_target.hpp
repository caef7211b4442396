// What the engine was compiled for: results are bitwise identical for any thread count on one
// build, but shear scenes can differ in the last bits between builds for different instruction
// sets (README, known limits), so every result records this.
#pragma once
#include <string>

namespace dlsm {

/// Compiler and instruction-set extensions the engine library was built with, e.g.
/// "gcc 12.2.0; x86-64 sse2 avx avx2 fma".
std::string build_target();

}  // namespace dlsm
