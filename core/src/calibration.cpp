#include "dlsm/calibration.hpp"

#include <cmath>
#include <string>

#include "dlsm/errors.hpp"

namespace dlsm {

double max_poisson_ratio(Formulation f) {
  return f == Formulation::PlaneStress ? 1.0 / 3.0 : 0.25;
}

SpringStiffness calibrate(double E, double nu, double alpha, Formulation f) {
  require_range("E (Young's modulus, Pa)", E, 0.0, INFINITY);
  require_range("alpha (microstructure coefficient, 1/m)", alpha, 0.0, INFINITY);
  const double nu_max = max_poisson_ratio(f);
  const char* name = f == Formulation::ThreeD        ? "3D"
                     : f == Formulation::PlaneStress ? "plane stress"
                                                     : "plane strain";
  if (!(nu > -1.0 && nu <= nu_max)) {
    throw_invalid("nu (Poisson's ratio)", nu,
                  std::string("(-1, ") + (nu_max > 0.3 ? "1/3" : "1/4") + "] in " + name +
                      ": above it the DLSM shear stiffness k_s is negative, which is not verified "
                      "on cracked lattices (docs/model.md, 'The shear spring in 3D')");
  }
  SpringStiffness k{};
  switch (f) {
    case Formulation::ThreeD:  // paper eqs 1-2
      k.k_n = 3.0 * E / (alpha * (1.0 - 2.0 * nu));
      k.k_s = 3.0 * E * (1.0 - 4.0 * nu) / (alpha * (1.0 + nu) * (1.0 - 2.0 * nu));
      break;
    case Formulation::PlaneStress:
      k.k_n = 2.0 * E / (alpha * (1.0 - nu));
      k.k_s = 2.0 * E * (1.0 - 3.0 * nu) / (alpha * (1.0 - nu * nu));
      break;
    case Formulation::PlaneStrain:
      k.k_n = 2.0 * E / (alpha * (1.0 + nu) * (1.0 - 2.0 * nu));
      k.k_s = k.k_n * (1.0 - 4.0 * nu);
      break;
  }
  // Exactly zero at the limit, so the shear law is skipped rather than run with round-off.
  if (std::abs(k.k_s) < 1e-14 * k.k_n) k.k_s = 0.0;
  return k;
}

double fracture_softening_strain(int dim, double spacing, double thickness, double k_n,
                                 double failure_strain, double fracture_energy) {
  if (dim != 2 && dim != 3) throw_invalid("lattice dimension", dim, "2 or 3");
  require_range("spacing (d, m)", spacing, 0.0, INFINITY);
  if (dim == 2) require_range("thickness (h, m)", thickness, 0.0, INFINITY);
  require_range("k_n (normal stiffness, N/m)", k_n, 0.0, INFINITY);
  require_range("failure_strain (sigma_t*/E, eq 13)", failure_strain, 0.0, INFINITY);
  require_range("fracture_energy (G_f, J/m^2)", fracture_energy, 0.0, INFINITY);
  // The l0^2 of the bonds a crack normal to x cuts per unit area (calibration.hpp):
  // 2D: per particle the bonds at 0, 60, 120 deg give d^2 (d + d/2 + d/2) = 2 d^3 over the
  // cell (sqrt 3 / 2) d^2 h; 3D: the axial bond d^2 d and four face diagonals 2 d^2 d over d^3.
  const double S = dim == 2 ? 4.0 * spacing / (std::sqrt(3.0) * thickness) : 9.0;
  return 2.0 * fracture_energy / (S * k_n * failure_strain);
}

}  // namespace dlsm
