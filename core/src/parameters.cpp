// Validation of ModelParameters and the conversion of its durations into step counts.
#include "dlsm/parameters.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "dlsm/errors.hpp"

namespace dlsm {

namespace {

const std::string kPrefix = "ModelParameters.";

void require(const char* field, const char* what, double v, double lo, double hi,
             bool closed_lo = false, bool closed_hi = false) {
  const std::string name = kPrefix + field + " (" + what + ")";
  require_set(name, v);
  require_range(name, v, lo, hi, closed_lo, closed_hi);
}

void require_flag(const char* field, const std::optional<bool>& v) {
  if (!v) throw InvalidParameter(kPrefix + field + " is not set: the engine has no defaults");
}

/// Exactly one of a duration [s] and a step count.
void require_one(const char* duration, double seconds, const char* steps, std::int64_t n) {
  if (is_set(seconds) == is_set(n))
    throw InvalidParameter(kPrefix + duration + " and " + kPrefix + steps + " are " +
                           (is_set(n) ? "both set" : "both unset") + ": set exactly one");
}

}  // namespace

void validate(const ModelParameters& p) {
  require("k_n", "normal stiffness, N/m", p.k_n, 0.0, INFINITY);
  require("k_s", "shear stiffness, N/m", p.k_s, 0.0, INFINITY, true);
  require("density", "kg/m^3", p.density, 0.0, INFINITY);
  require("damping", "coefficient, 1/s", p.damping, 0.0, INFINITY, true);
  require("dt_safety", "fraction of the stability limit", p.dt_safety, 0.0, 1.0, false, true);
  require("dt", "s; 0 = dt_safety x the stability limit", p.dt, 0.0, INFINITY, true);
  require_flag("water_bonds", p.water_bonds);
  require_flag("spring_failure", p.spring_failure);
  if (*p.water_bonds) {
    require("air_entry_strain", "sigma_s*/E, eq 12", p.air_entry_strain, 0.0, INFINITY);
    require("weak_factor", "kappa, weak air-entry factor", p.weak_factor, 0.0, 1.0, true, true);
  }
  if (*p.spring_failure) {
    require("failure_strain", "sigma_t*/E, eq 13", p.failure_strain, 0.0, INFINITY);
    if (!p.failure_law)
      throw InvalidParameter(kPrefix + "failure_law is not set: the engine has no defaults "
                             "(brittle: the paper's eq 13; softening: a fracture energy)");
    if (*p.failure_law == FailureLaw::softening) {
      require("softening_strain", "eps_f = u_f / l0, end of the softening branch",
              p.softening_strain, 0.0, INFINITY);
      if (!(p.softening_strain > p.failure_strain)) {
        std::ostringstream os;
        os << kPrefix << "softening_strain (eps_f = u_f / l0) = " << p.softening_strain
           << " is invalid: it must exceed " << kPrefix << "failure_strain = " << p.failure_strain
           << " (u_f <= u* would snap back: a smaller spacing or a larger fracture energy)";
        throw InvalidParameter(os.str());
      }
    } else if (*p.failure_law != FailureLaw::brittle) {
      throw InvalidParameter(kPrefix + "failure_law is invalid: brittle or softening");
    }
  }
  require_one("drying_duration", p.drying_duration, "drying_steps", p.drying_steps);
  if (is_set(p.drying_duration))
    require("drying_duration", "tau, s", p.drying_duration, 0.0, INFINITY);
  else if (p.drying_steps < 1)
    throw_invalid(kPrefix + "drying_steps (tau in steps)", p.drying_steps, ">= 1");
  require_one("relax_duration", p.relax_duration, "relax_steps", p.relax_steps);
  if (is_set(p.relax_duration))
    require("relax_duration", "s", p.relax_duration, 0.0, INFINITY, true);
  else if (p.relax_steps < 0)
    throw_invalid(kPrefix + "relax_steps", p.relax_steps, ">= 0");
  require("hold_duration", "drying hold after a spring failure, s; 0 = none", p.hold_duration,
          0.0, INFINITY, true);
}

std::int64_t steps_in(double seconds, double dt) {
  return static_cast<std::int64_t>(std::nearbyint(seconds / dt));
}

StepCounts step_counts(const ModelParameters& p, double dt) {
  StepCounts n;
  n.drying = is_set(p.drying_steps) ? p.drying_steps
                                    : std::max<std::int64_t>(1, steps_in(p.drying_duration, dt));
  n.relax = is_set(p.relax_steps) ? p.relax_steps : steps_in(p.relax_duration, dt);
  n.hold = p.hold_duration > 0.0 ? std::max<std::int64_t>(1, steps_in(p.hold_duration, dt)) : 0;
  return n;
}

}  // namespace dlsm
