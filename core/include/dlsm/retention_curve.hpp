// The water bond's suction from a soil-water retention curve (van Genuchten 1980), for the
// air-entry test of eqs 10-12 (docs/model.md, "Suction from the retention curve").
//
// A water bond stands for the pore throats between two particles. With the curve, its suction at
// water content w is the curve's psi(w), in the same units as the air-entry values that
// heterogeneity.air_entry: van_genuchten draws from the same curve: as a strain,
//
//     s(w) = (sigma_s* / E) psi_a(S_e(w)) / psi_a(1/2),  psi_a(S) = (S^(-1/m) - 1)^(1/n),
//     S_e(w) = (w - w_r) / (w_s - w_r),  m = 1 - 1/n,
//
// so the median pore drains at sigma_s* (a of the curve drops out), and a bond whose entry value
// was drawn at rank U drains, its spring unloaded (u_n = 0), exactly when S_e(w) <= 1 - U: the
// drained fraction at w is the curve's. The force on the particles stays eq 9a (the shrinkage
// law, eqs 5 and 14); in a free body the springs are compressed by eps_s l0, so fewer drain.
#pragma once

#include <vector>

#include "dlsm/errors.hpp"

namespace dlsm {

struct RetentionCurve {
  double residual_water = kUnset;  ///< w_r: gravimetric water content where S_e = 0
  double saturated_water = kUnset;  ///< w_s: where S_e = 1 (the scene layer: drying.w0)
  double n = kUnset;              ///< the curve's shape (> 1)
  double median_strain = kUnset;  ///< s where S_e = 1/2: sigma_s* / E (the air-entry strain)
  void validate() const;          ///< names each field as RetentionCurve.<field>
  /// S_e(w), clamped to [0, 1].
  double effective_saturation(double w) const;
  /// s(w) (header comment): 0 at S_e = 1, +inf at S_e = 0 (and where it exceeds the doubles),
  /// never NaN. The same bits on every machine (powers from IEEE arithmetic alone, within about
  /// 1e-13 relative for n >= 1.05: a power e^(y ln x) carries the rounding of y ln x).
  double suction_strain(double w) const;
  /// s of each water content in w, into s (resized).
  void suction_strains(const std::vector<double>& w, std::vector<double>* s) const;
};

}  // namespace dlsm
