// Drying schedule: linear shrinkage strain eps_s(t) per bond direction and water content w(t).
#pragma once
#include "dlsm/errors.hpp"

namespace dlsm {

enum class DryingLaw { Exponential = 0, Linear = 1 };

/// eps_s(t) = 1 - exp(-a t / tau) (paper eq 5, per direction) or (eps_v^f / 3) t / tau (eq 6);
/// w(t) = w0 - (w0 - w_f) t / tau. After t = tau both are held at their final values
/// (the system may relax further).
struct DryingSchedule {
  DryingLaw law = DryingLaw::Exponential;
  double a = kUnset;            ///< exponent of eq 5 [-] (exponential law)
  double eps_v_final = kUnset;  ///< final volumetric strain of eq 6 [-] (linear law)
  double tau = kUnset;          ///< drying duration [s] (in a Model: set from its durations)
  double w0 = kUnset;           ///< initial water content [-]
  double w_final = kUnset;      ///< final water content [-]

  void validate() const;
  double shrinkage_strain(double t) const;
  double water_content(double t) const;
};

/// The exact calibration of a from eq 14: a = -ln(1 - eps_v^f / 3). The paper prints
/// a = 0.0483, which equals eps_v^f / 3 (the first-order approximation).
double exponent_from_volumetric_strain(double eps_v_final);

}  // namespace dlsm
