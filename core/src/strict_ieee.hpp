// Included by the files whose arithmetic must be strict IEEE double to give the same bits
// on every machine (portable_math.cpp, retention_curve.cpp): no fused multiply-add (contraction
// turned 37 % of the double-double results wrong by up to 23 ulp in a review), no reassociation,
// no extended precision. The engine is built with -ffp-contract=off; these files also say so
// themselves, and refuse flags that break it.
#pragma once
#include <cfloat>

#if defined(__clang__)
#pragma clang fp contract(off)
#elif defined(__GNUC__)
#pragma GCC optimize("fp-contract=off")
#endif
#if defined(__FAST_MATH__) || (defined(__FINITE_MATH_ONLY__) && __FINITE_MATH_ONLY__)
#error "strict IEEE arithmetic needed (strict_ieee.hpp): build without -ffast-math"
#endif
#if FLT_EVAL_METHOD != 0
#error "double arithmetic in double precision needed (strict_ieee.hpp: FLT_EVAL_METHOD 0)"
#endif
