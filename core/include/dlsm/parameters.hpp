// The engine's inputs: every constant and duration of a model, given explicitly (no defaults
// here; the scene layer owns them). An unset value is refused by the Model, naming it.
#pragma once
#include <cstdint>
#include <optional>

#include "dlsm/drying_schedule.hpp"
#include "dlsm/errors.hpp"

namespace dlsm {

/// What a spring does past its tensile limit u* = failure_strain x l0 (eq 13).
enum class FailureLaw {
  brittle = 0,    ///< the paper's rule: the spring breaks at u* (no fracture energy)
  softening = 1,  ///< linear softening from u* to u_f = softening_strain x l0, then broken
};

/// Physical and numerical constants of a model (SI units). Durations come in seconds, or (the
/// pseudo-time mode) in steps; the Model turns them into step counts once dt is known.
struct ModelParameters {
  double k_n = kUnset;        ///< normal stiffness [N/m]
  double k_s = kUnset;        ///< shear stiffness [N/m]; 0 skips the shear law entirely
  double density = kUnset;    ///< [kg/m^3]; particle mass = density V / N
  double damping = kUnset;    ///< mass-proportional damping coefficient c [1/s]
  double dt = kUnset;         ///< time step [s]; 0 = dt_safety x the stability limit
  double dt_safety = kUnset;  ///< fraction of the stability limit 2 / omega_max used when dt = 0
  std::optional<bool> water_bonds;     ///< suction force law (eqs 8-10); false skips it
  std::optional<bool> spring_failure;  ///< tension failure of springs (eq 13)
  double air_entry_strain = kUnset;  ///< sigma_s* / E (eq 12): u_w* = this x l0 (water bonds)
  double weak_factor = kUnset;       ///< kappa: weak water bonds fail at kappa u_w* (water bonds)
  double failure_strain = kUnset;    ///< sigma_t* / E (eq 13): u* = this x l0 (spring failure)
  /// The failure law of springs (spring failure): brittle (the paper) or linear softening.
  std::optional<FailureLaw> failure_law;
  /// eps_f (softening law): the tension falls linearly from k_n u* at u* to 0 at
  /// u_f = this x l0; must exceed failure_strain (u_f <= u* would snap back). From the fracture
  /// energy by fracture_softening_strain (calibration.hpp).
  double softening_strain = kUnset;
  /// Drying law (water bonds). Its tau is set by the Model from the drying duration; a tau given
  /// here must be unset or equal to it.
  DryingSchedule drying;
  /// The drying phase (tau of eqs 5-6): exactly one of a duration [s] or a step count (the
  /// pseudo-time mode, tau = drying_steps x dt).
  double drying_duration = kUnset;
  std::int64_t drying_steps = kUnsetSteps;
  /// The relaxation after tau, drying held at its end: exactly one of [s] or steps.
  double relax_duration = kUnset;
  std::int64_t relax_steps = kUnsetSteps;
  /// Adaptive quasi-static drying: after a step with a spring failure the drying clock stops
  /// this long [s] (restarted by every new failure); 0 = never.
  double hold_duration = kUnset;
};

/// Checks every value that does not need the lattice (names each as ModelParameters.<field>).
void validate(const ModelParameters& p);

/// Step counts of the durations, at step dt.
struct StepCounts {
  std::int64_t drying;  ///< max(1, round(drying_duration / dt)), or drying_steps
  std::int64_t relax;   ///< round(relax_duration / dt), or relax_steps
  std::int64_t hold;    ///< max(1, round(hold_duration / dt)), or 0 if hold_duration = 0
};
/// Rounding half to even (as Python's round), under the default rounding mode.
std::int64_t steps_in(double seconds, double dt);
StepCounts step_counts(const ModelParameters& p, double dt);

}  // namespace dlsm
