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

/// eps_f = u_f / l0 of the softening law (FailureLaw::softening) for a fracture energy G_f
/// [J/m^2]: a bond dissipates F* u_f / 2 = k_n eps_t eps_f l0^2 / 2 (F* = k_n u*, u* = eps_t l0),
/// and a plane crack normal to x cuts, per unit area, the bonds whose sum of l0^2 is
/// S = sum_b l0_b^2 |X_b . e_x| / V (the bonds of a cell volume V, X_b = l0_b n_b):
///   2D hexagonal (bonds d at 0, 60, 120 deg; V = (sqrt 3 / 2) d^2 h per particle):
///     S = 4 d / (sqrt 3 h)   ->  eps_f = sqrt(3) G_f h / (2 k_n eps_t d)
///   3D cubic + face diagonals (one axial bond d and four diagonals d sqrt 2 cross; V = d^3):
///     S = 9                  ->  eps_f = 2 G_f / (9 k_n eps_t)
/// so that G_f = S k_n eps_t eps_f / 2 (docs/model.md, "Fracture energy (softening law)").
/// dim 2 or 3; thickness h is read in 2D only.
double fracture_softening_strain(int dim, double spacing, double thickness, double k_n,
                                 double failure_strain, double fracture_energy);

/// Largest nu for which k_s >= 0.
double max_poisson_ratio(Formulation f);

}  // namespace dlsm
