#include "dlsm/retention_curve.hpp"

#include <cmath>

#include "dlsm/errors.hpp"

// The powers below must give the same bits on every machine (one differing suction changes every
// later bit of a cracking run), so they are built from IEEE additions, multiplications, divisions
// and exact scalings (frexp, ldexp) only: no fused multiply-add, no libm. The C library's pow picks
// code paths by CPU at run time; the double-double expm1 and log1p of portable_math.cpp are exact
// to the last bit but cost about 1 us each, and the curve needs three per particle at each solve of
// the moisture field (with them the curve made the field's step 3.4 times slower on a plate of
// 27,081 particles; 2026-12-25, M1).
#include "strict_ieee.hpp"

namespace dlsm {

namespace {
// ln 2 split so that k ln2_hi is exact for |k| < 2^11 (Cody and Waite; fdlibm's constants).
constexpr double kLn2Hi = 6.93147180369123816490e-01, kLn2Lo = 1.90821492927058770002e-10;
constexpr double kInvLn2 = 1.44269504088896338700e+00, kHalfLn2 = 0.34657359027997265471;

/// 1 / (k + 1)! for k = 0..16 and 1 / (2k + 1) for k = 0..12, folded at compile time (the same
/// correctly rounded quotients as at run time; 17! < 2^53, so every factorial is exact).
struct Coefficients {
  double inv_fact_next[17], inv_odd[13];
  constexpr Coefficients() : inv_fact_next(), inv_odd() {
    double fact = 1.0;
    for (int k = 0; k < 17; ++k) { fact *= (k + 1); inv_fact_next[k] = 1.0 / fact; }
    for (int k = 0; k < 13; ++k) inv_odd[k] = 1.0 / (2 * k + 1);
  }
};
constexpr Coefficients kC{};

/// e^r - 1 for |r| <= ln 2 / 2: r sum_{k=0}^{16} r^k / (k + 1)! (truncation below 1e-17 relative).
double expm1_small(double r) {
  double p = kC.inv_fact_next[16];
  for (int k = 15; k >= 0; --k) p = p * r + kC.inv_fact_next[k];
  return r * p;
}

/// e^x for a finite x: x = k ln 2 + r, |r| <= ln 2 / 2, e^x = 2^k (1 + expm1_small(r)).
double exp_plain(double x) {
  if (x > 709.782712893384) return INFINITY;  // ln DBL_MAX
  if (x < -745.2) return 0.0;
  const double k = std::floor(x * kInvLn2 + 0.5);
  const double r = (x - k * kLn2Hi) - k * kLn2Lo;
  return std::ldexp(1.0 + expm1_small(r), static_cast<int>(k));
}

/// e^x - 1, without the cancellation of exp_plain(x) - 1 for small x.
double expm1_plain(double x) { return std::fabs(x) <= kHalfLn2 ? expm1_small(x) : exp_plain(x) - 1.0; }

/// ln x for a finite x > 0: x = 2^e f with f in [sqrt(1/2), sqrt(2)), ln f = 2 atanh z,
/// z = (f - 1) / (f + 1) (|z| <= 0.172), its odd series to z^25 (truncation below 1e-19).
double log_plain(double x) {
  int e = 0;
  double f = std::frexp(x, &e);  // [1/2, 1)
  if (f < 0.70710678118654752440) { f *= 2.0; --e; }
  const double z = (f - 1.0) / (f + 1.0), z2 = z * z;  // f - 1 is exact (Sterbenz)
  double p = kC.inv_odd[12];  // 1 / 25
  for (int k = 11; k >= 0; --k) p = p * z2 + kC.inv_odd[k];
  const double de = static_cast<double>(e);
  return de * kLn2Hi + (de * kLn2Lo + 2.0 * z * p);
}

/// psi_a(S) = (S^(-1/m) - 1)^(1/n): a psi at effective saturation S in (0, 1), +inf where it
/// exceeds the doubles (n near 1 on a nearly dry soil), never NaN.
double scaled_suction(double S, double n) {
  const double m = 1.0 - 1.0 / n;
  const double u = -log_plain(S) / m;  // ln S^(-1/m) > 0
  // ln(S^(-1/m) - 1) = u + ln(1 - e^-u): for u > 36, -e^-u to 1e-32 (S^(-1/m) would overflow
  // the doubles from u = 709.8 on, and its logarithm would be NaN).
  const double log_t = u > 36.0 ? u - exp_plain(-u) : log_plain(expm1_plain(u));
  return exp_plain(log_t / n);
}
}  // namespace

void RetentionCurve::validate() const {
  require_set("RetentionCurve.n", n);
  require_set("RetentionCurve.saturated_water", saturated_water);
  require_set("RetentionCurve.residual_water", residual_water);
  require_set("RetentionCurve.median_strain", median_strain);
  require_range("RetentionCurve.n (van Genuchten shape)", n, 1.0, 10.0, false, true);
  require_range("RetentionCurve.saturated_water (w_s)", saturated_water, 0.0, 10.0, false, true);
  require_range("RetentionCurve.residual_water (w_r)", residual_water, 0.0, saturated_water, true, false);
  require_range("RetentionCurve.median_strain (sigma_s* / E)", median_strain, 0.0, INFINITY, false, false);
}

double RetentionCurve::effective_saturation(double w) const {
  const double S = (w - residual_water) / (saturated_water - residual_water);
  return S < 0.0 ? 0.0 : S > 1.0 ? 1.0 : S;
}

namespace {
double suction_at(const RetentionCurve& c, double w, double scale) {
  const double S = c.effective_saturation(w);
  if (S >= 1.0) return 0.0;
  if (S <= 0.0) return INFINITY;
  return scale * scaled_suction(S, c.n);
}
}  // namespace

double RetentionCurve::suction_strain(double w) const {
  return suction_at(*this, w, median_strain / scaled_suction(0.5, n));
}

void RetentionCurve::suction_strains(const std::vector<double>& w, std::vector<double>* s) const {
  const double scale = median_strain / scaled_suction(0.5, n);
  s->resize(w.size());
  for (std::size_t i = 0; i < w.size(); ++i) (*s)[i] = suction_at(*this, w[i], scale);
}

}  // namespace dlsm
