#include "dlsm/retention_curve.hpp"

#include <cmath>

#include "dlsm/errors.hpp"
#include "dlsm/portable_math.hpp"

namespace dlsm {

namespace {
/// x^y for x > 0 from the portable expm1 and log1p (glibc's pow may differ in the last bit
/// between machines, and one bit changes every later bit of a cracking run).
double portable_pow(double x, double y) { return 1.0 + expm1_portable(y * log1p_portable(x - 1.0)); }

/// psi_a(S) = (S^(-1/m) - 1)^(1/n): a psi at effective saturation S in (0, 1).
double scaled_suction(double S, double n) {
  const double m = 1.0 - 1.0 / n;
  return portable_pow(portable_pow(S, -1.0 / m) - 1.0, 1.0 / n);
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

double RetentionCurve::suction_strain(double w) const {
  const double S = effective_saturation(w);
  if (S >= 1.0) return 0.0;
  if (S <= 0.0) return INFINITY;
  return median_strain * scaled_suction(S, n) / scaled_suction(0.5, n);
}

}  // namespace dlsm
