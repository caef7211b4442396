#include "dlsm/portable_math.hpp"

#include <cmath>
#include <limits>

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

/// e^x - 1 for a double-double x with |x| <= 709.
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

}  // namespace

double expm1_portable(double x) {
  if (std::isnan(x)) return x;
  if (x > 709.8) return std::numeric_limits<double>::infinity();
  if (x < -40.0) return -1.0;  // e^x < 2^-57: rounds to -1
  const DD e = expm1_dd({x, 0.0});
  return e.hi + e.lo;
}

double log1p_portable(double y) {
  if (std::isnan(y) || y < -1.0) return std::numeric_limits<double>::quiet_NaN();
  if (y == -1.0) return -std::numeric_limits<double>::infinity();
  if (y == 0.0 || std::isinf(y)) return y;
  // Newton's method on expm1(x) = y in double-double, from the C library's value (a few ulp from
  // the root, whatever its code path): each step squares the relative error, so two steps reach
  // about 2^-104 and the start leaves no trace in the rounded result.
  DD x{std::log1p(y), 0.0};
  for (int it = 0; it < 2; ++it) {
    const DD e = expm1_dd(x);
    const DD r = add(e, {-y, 0.0});                     // expm1(x) - y
    const double step = (r.hi + r.lo) / (1.0 + e.hi);  // / expm1'(x) = 1 + expm1(x)
    x = add(x, {-step, 0.0});
  }
  return x.hi + x.lo;
}

}  // namespace dlsm
