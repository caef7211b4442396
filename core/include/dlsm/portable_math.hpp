// expm1 and log1p with the same bits on every machine (paper eqs 5 and 14).
//
// The C library's versions are not: glibc picks code paths by CPU at run time (FMA or not), and
// with glibc 2.36 on x86-64 the two paths differ in the last bit for about 1 argument in 1,400
// (expm1) and 1 in 46,000 (log1p). One differing step of the drying schedule changes every later
// bit of a cracking run. These are computed in double-double arithmetic (about 106 bits) from
// IEEE additions, multiplications and divisions (and exact scalings) only, then rounded once:
// the error before rounding is below 2^-95 relative (2^-61 within a few ulp of y = -1 for
// log1p), so they are correctly rounded except where the exact value lies that close to a
// halfway point (tests/test_portable_math.py checks them against mpmath), and the same on every
// machine.
#pragma once

namespace dlsm {

/// e^x - 1.
double expm1_portable(double x);
/// ln(1 + y); -inf at y = -1, NaN below.
double log1p_portable(double y);

}  // namespace dlsm
