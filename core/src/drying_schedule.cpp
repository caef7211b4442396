#include "dlsm/drying_schedule.hpp"

#include <algorithm>
#include <cmath>

#include "dlsm/errors.hpp"
#include "dlsm/portable_math.hpp"

namespace dlsm {

void DryingSchedule::validate() const {
  const auto check = [](const char* name, double v, double lo, double hi, bool closed_lo,
                        bool closed_hi) {
    require_set(name, v);
    require_range(name, v, lo, hi, closed_lo, closed_hi);
  };
  check("DryingSchedule.tau (drying duration, s)", tau, 0.0, INFINITY, false, false);
  if (law == DryingLaw::Exponential) {
    check("DryingSchedule.a (exponent of eq 5)", a, 0.0, 1.0, true, false);
  } else {
    check("DryingSchedule.eps_v_final (final volumetric strain, eq 6)", eps_v_final, 0.0, 1.0,
          true, false);
  }
  check("DryingSchedule.w0 (initial water content)", w0, 0.0, 10.0, true, false);
  check("DryingSchedule.w_final (final water content)", w_final, 0.0, w0, true, true);
}

double DryingSchedule::shrinkage_strain(double t) const {
  const double s = std::min(std::max(t / tau, 0.0), 1.0);
  if (law == DryingLaw::Exponential) return -expm1_portable(-a * s);  // eq 5: 1 - exp(-a t/tau)
  return eps_v_final / 3.0 * s;                                   // eq 6, per direction
}

double DryingSchedule::water_content(double t) const {
  const double s = std::min(std::max(t / tau, 0.0), 1.0);
  return w0 - (w0 - w_final) * s;
}

double exponent_from_volumetric_strain(double eps_v_final) {
  require_range("eps_v_final (final volumetric strain)", eps_v_final, 0.0, 3.0);
  return -log1p_portable(-eps_v_final / 3.0);  // eq 14
}

}  // namespace dlsm
