// Water content as a field: moisture diffusion between particles and evaporation at exposed
// surfaces (docs/model.md, "Drying as a process"). Implicit Euler steps of a finite-volume
// Laplacian on the bond graph, solved by a sparse Cholesky factorisation (Eigen).
#pragma once
#include <cstdint>
#include <memory>
#include <vector>

#include "dlsm/bond_network.hpp"
#include "dlsm/errors.hpp"

namespace dlsm {

/// Evaporation rate E at an exposed surface [m/s of liquid water].
enum class EvaporationLaw {
  constant = 0,  ///< E = E0 (the constant-rate stage)
  linear = 1,    ///< E = E0 (w - w_f) / (w0 - w_f): a linear exchange with the air, 0 at w_f
};

/// Constants of the moisture field (SI units; no defaults here: the scene layer owns them).
struct MoistureParameters {
  double diffusivity = kUnset;       ///< D [m^2/s] (constant)
  double evaporation_rate = kUnset;  ///< E0 [m/s of liquid water]
  EvaporationLaw law = EvaporationLaw::linear;
  double water_per_solid = kUnset;   ///< rho_w / rho_d [-]: w lost per unit volume of water per unit volume of soil
  double duration = kUnset;          ///< physical drying time T [s]; the drying clock's tau maps onto it
  std::int64_t updates = kUnsetSteps;  ///< implicit steps over T (each of T / updates)
  bool crack_faces = false;          ///< failed springs expose their ends as drying surfaces
  void validate() const;  ///< names each field as MoistureParameters.<field>
};

/// w_i(t) of every particle: V_i dw_i/dt = sum_j c_ij (w_j - w_i) - r A_i E(w_i) with
/// c_ij = dim D (V_i + V_j) / S (S = sum of l0^2 over an interior particle's bonds: second-order
/// for isotropic lattices, the finite-volume D A / l on cubic and hexagonal ones; dim 1 for a
/// chain), r = rho_w / rho_d, A_i the exposed area.
class MoistureField {
 public:
  /// ``conducts``: which bonds carry moisture (nullptr: all); ``second_moment``: S, the sum of
  /// l0^2 over a fully bonded particle's conducting bonds (0: the mean over the particles with
  /// the most of them), which sets the conductances c_ij = dim D (V_i + V_j) / S.
  MoistureField(const MoistureParameters& p, int dim, const BondNetwork& bonds,
                std::vector<double> volume, std::vector<double> exposed_area, double w0,
                double w_final, const std::vector<std::uint8_t>* conducts = nullptr,
                double second_moment = 0.0);
  MoistureField(const MoistureField& other);
  MoistureField& operator=(const MoistureField&) = delete;
  ~MoistureField();

  /// One implicit Euler step of dt [s]: (M + dt (K + H)) w+ = M w + dt (H w_f - f_c), with
  /// M = diag(V), K the graph Laplacian, H the linear law's exchange, f_c the constant flux.
  void step(double dt);
  /// Adds `area` [m^2] of drying surface to particle p (a crack face); takes effect next step.
  void expose(std::int32_t p, double area);
  const std::vector<double>& water() const { return w_; }
  const std::vector<double>& exposed_area() const { return area_; }
  const std::vector<double>& volume() const { return volume_; }
  /// sum_i V_i w_i [m^3] (water mass / rho_d), and the surface flux integrated so far in the
  /// same units: water lost = evaporated() exactly, up to round-off.
  double water_volume() const;
  double evaporated() const { return evaporated_; }
  const MoistureParameters& parameters() const { return p_; }

 private:
  struct Solver;  // Eigen's matrices and factorisation (moisture.cpp), kept out of this header
  void assemble();
  MoistureParameters p_;
  std::vector<double> volume_, area_, w_;
  std::vector<std::int32_t> bi_, bj_;  // bond ends
  std::vector<double> conductance_;    // c_ij per bond [m^3/s]
  double w0_, wf_, evaporated_ = 0.0, factored_dt_ = -1.0;
  std::unique_ptr<Solver> solver_;
};

}  // namespace dlsm
