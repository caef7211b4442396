#include "dlsm/portable_math.hpp"

#include <cfloat>
#include <cmath>
#include <limits>

// The error-free transformations below are exact only in strict IEEE double arithmetic
// (strict_ieee.hpp).
#include "strict_ieee.hpp"

namespace dlsm {

namespace {

// Double-double numbers hi + lo, |lo| <= ulp(hi) / 2 (Dekker 1971; Hida, Li, Bailey 2001), from
// error-free transformations that need no fused multiply-add (the engine is built without
// contraction, and test no_fused_multiply_add checks that none is emitted).
struct DD {
  double hi, lo;
};

inline DD quick_two_sum(double a, double b) {  // |a| >= |b|
  const double s = a + b;
  return {s, b - (s - a)};
}

inline DD two_sum(double a, double b) {
  const double s = a + b, bb = s - a;
  return {s, (a - (s - bb)) + (b - bb)};
}

inline DD two_prod(double a, double b) {
  constexpr double kSplit = 134217729.0;  // 2^27 + 1
  const double p = a * b;
  const double ca = kSplit * a, ah = ca - (ca - a), al = a - ah;
  const double cb = kSplit * b, bh = cb - (cb - b), bl = b - bh;
  return {p, ((ah * bh - p) + ah * bl + al * bh) + al * bl};
}

inline DD add(DD a, DD b) {
  DD s = two_sum(a.hi, b.hi);
  const DD t = two_sum(a.lo, b.lo);
  s.lo += t.hi;
  s = quick_two_sum(s.hi, s.lo);
  s.lo += t.lo;
  return quick_two_sum(s.hi, s.lo);
}

inline DD mul(DD a, DD b) {
  DD p = two_prod(a.hi, b.hi);
  p.lo += a.hi * b.lo + a.lo * b.hi;
  return quick_two_sum(p.hi, p.lo);
}

inline DD div(DD a, double n) {
  const double q1 = a.hi / n;
  const DD p = two_prod(q1, n);
  const DD r = add(a, {-p.hi, -p.lo});
  return quick_two_sum(q1, (r.hi + r.lo) / n);
}

inline DD scale(DD a, int k) { return {std::ldexp(a.hi, k), std::ldexp(a.lo, k)}; }  // exact

/// e^x - 1 for a double-double x with |x| <= 700 (no overflow inside).
DD expm1_dd(DD x) {
  // Halve x until |x| <= 1/2 (exact), sum the Taylor series there, then double back with
  // expm1(2y) = expm1(y) (expm1(y) + 2), which keeps the relative accuracy near x = 0.
  int k = 0;
  while (std::fabs(x.hi) > 0.5) { x.hi *= 0.5; x.lo *= 0.5; ++k; }
  // Horner: x (1 + x/2 (1 + x/3 (1 + ... (1 + x/26)))); the dropped terms are < 2^-110.
  DD t{1.0, 0.0};
  for (int n = 26; n >= 2; --n) t = add({1.0, 0.0}, div(mul(t, x), n));
  DD e = mul(x, t);
  for (; k > 0; --k) e = mul(e, add(e, {2.0, 0.0}));
  return e;
}

/// ln(1 + y) for -1 < y <= 2^1000, y != 0, as a double-double: Newton's method on
/// expm1(x) = y from the C library's value (a few ulp from the root, whatever its code path);
/// each step squares the relative error. The result keeps about 2^-95 relative accuracy (about
/// 2^-61 within a few ulp of y = -1, where 1 / (1 + y) amplifies expm1's absolute error), so a
/// start 1 ulp away changed none of 600,000 rounded results in a review.
DD log1p_dd(double y) {
  DD x{std::log1p(y), 0.0};
  for (int it = 0; it < 2; ++it) {
    const DD e = expm1_dd(x);
    const DD r = add(e, {-y, 0.0});                     // expm1(x) - y
    const double step = (r.hi + r.lo) / (1.0 + e.hi);  // / expm1'(x) = 1 + expm1(x)
    x = add(x, {-step, 0.0});
  }
  return x;
}

}  // namespace

double expm1_portable(double x) {
  if (std::isnan(x) || x == 0.0) return x;  // keeps the sign of zero
  if (x > 710.0) return std::numeric_limits<double>::infinity();  // e^710 > DBL_MAX
  if (x < -40.0) return -1.0;  // e^x < 2^-57: rounds to -1
  if (x > 700.0) {
    // e^x - 1 rounds to e^x here. Square e^(x/2) scaled by 2^-512 (exact), so nothing overflows
    // before the last, exact scaling by 2^1024 (inf where the result is above DBL_MAX).
    const DD h = scale(add(expm1_dd({0.5 * x, 0.0}), {1.0, 0.0}), -512);
    const DD e = mul(h, h);
    return std::ldexp(e.hi + e.lo, 1024);
  }
  const DD e = expm1_dd({x, 0.0});
  return e.hi + e.lo;
}

double log1p_portable(double y) {
  if (std::isnan(y) || y < -1.0) return std::numeric_limits<double>::quiet_NaN();
  if (y == -1.0) return -std::numeric_limits<double>::infinity();
  if (y == 0.0 || std::isinf(y)) return y;
  if (y > 0x1p1000) {
    // ln(1 + y) rounds to ln y = ln m + k ln 2 with y = m 2^k, m in [1/2, 1) (frexp is exact).
    int k = 0;
    const double m = std::frexp(y, &k);
    constexpr DD kLn2{0x1.62e42fefa39efp-1, 0x1.abc9e3b39803fp-56};
    DD kln2 = two_prod(static_cast<double>(k), kLn2.hi);
    kln2.lo += static_cast<double>(k) * kLn2.lo;
    const DD r = add(log1p_dd(m - 1.0), quick_two_sum(kln2.hi, kln2.lo));  // m - 1 is exact
    return r.hi + r.lo;
  }
  const DD x = log1p_dd(y);
  return x.hi + x.lo;
}

}  // namespace dlsm
