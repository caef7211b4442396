// Cauchy-Born calibration of the spring stiffnesses from E and nu (paper eqs 1-3, DESIGN 3.2).
#pragma once

namespace dlsm {

enum class Formulation { ThreeD = 0, PlaneStress = 1, PlaneStrain = 2 };

struct SpringStiffness {
  double k_n;  ///< normal spring stiffness [N/m]
  double k_s;  ///< shear spring stiffness [N/m]
};

/// k_n, k_s for a lattice with microstructure coefficient alpha = sum l0^2 / V [1/m]
/// (for 2D layers V = A h, so k is in N/m as in 3D).
/// 3D (eqs 1-2):      k_n = 3E / (alpha (1 - 2nu)),  k_s = 3E (1 - 4nu) / (alpha (1 + nu)(1 - 2nu))
/// plane stress:      k_n = 2E / (alpha (1 - nu)),   k_s = 2E (1 - 3nu) / (alpha (1 - nu^2))
/// plane strain:      k_n = 2E / (alpha (1 + nu)(1 - 2nu)), k_s = k_n (1 - 4nu)
/// Refuses nu where k_s < 0 (nu > 1/4 in 3D and plane strain, nu > 1/3 in plane stress):
/// a negative shear spring makes the lattice operator indefinite, see README "Accuracy".
SpringStiffness calibrate(double E, double nu, double alpha, Formulation f);

/// Largest nu for which k_s >= 0.
double max_poisson_ratio(Formulation f);

}  // namespace dlsm
