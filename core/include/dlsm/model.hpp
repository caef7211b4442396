// The DLSM system: particles, bonds, force laws, explicit integration and failure events.
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "dlsm/bond_network.hpp"
#include "dlsm/drying_schedule.hpp"
#include "dlsm/events.hpp"
#include "dlsm/gather_plan.hpp"
#include "dlsm/lattice.hpp"
#include "dlsm/local_strain.hpp"
#include "dlsm/moisture.hpp"
#include "dlsm/retention_curve.hpp"
#include "dlsm/parameters.hpp"
#include "dlsm/restraint.hpp"

namespace dlsm {

namespace detail_ {
template <int D>
struct View;  // raw pointers of the force sweep (bond_law.hpp)
}

/// Which laws a model runs: picks the compiled kernel (dispatch.hpp).
struct Laws {
  int dim;
  bool shear;    ///< k_s != 0
  bool water;    ///< water bonds (eqs 8-12)
  bool failure;  ///< spring failure (eq 13)
  bool softening = false;  ///< spring failure by linear softening (FailureLaw::softening)
  bool check() const { return water || failure; }  ///< failure checks in the sweep
};

class Model {
 public:
  /// Validates every parameter (an unset one is refused, naming it), resolves dt and converts
  /// the durations into step counts.
  Model(const Lattice& lattice, const ModelParameters& params, const Restraints& restraints,
        const std::vector<std::int32_t>& weak_bonds);

  /// Advance n explicit steps (central differences, paper eq 4). Throws NumericalInstability on
  /// NaN or runaway motion; the state is then left at the failing step.
  void advance(std::int64_t n);

  /// Forces on every particle at the current positions and time, without changing the state
  /// (for tests: equilibrium, Newton's third law, finite differences).
  void compute_forces(std::vector<double>* f) const;
  /// Elastic energy: springs (1/2 k_n u_n^2, compression only once broken), shear
  /// (1/2 k_s |u_s|^2) and restraint springs [J]. Deterministic for any thread count.
  double elastic_energy() const;
  double kinetic_energy() const;
  /// Energy dissipated by softening springs so far [J]: per bond, the area between its loading
  /// path and its unloading secant at the largest elongation u_m reached (bond_law.hpp:
  /// softening_dissipation); 0 under the brittle law.
  double dissipated_energy() const;
  /// Largest elongation each bond has reached [m] (softening law; empty under the brittle law).
  const std::vector<double>& max_elongation() const { return u_max_; }
  /// Virial stress of particle p: (1 / 2V_p) sum_j f_ij (x) X_ij, 3x3 row-major [Pa], with
  /// V_p = cell volume. Exact Cauchy stress of an interior particle under homogeneous strain.
  std::vector<double> particle_stress(int p) const;

  /// Largest eigenvalue of M^-1 K at the reference state, by power iteration [1/s^2].
  double omega_max_squared(int iterations = 200) const;
  double stable_dt() const;  ///< 2 / omega_max, less a margin (stable_step.cpp)

  void set_threads(int n);
  int threads() const { return threads_; }
  /// For each particle block, the thread that swept its first particle in the last step (-1:
  /// none); with more threads than blocks, some threads that worked are not listed.
  std::vector<int> last_thread_ids() const { return thread_ids_; }

  /// Water content as a field (moisture.hpp; docs/model.md, "Drying as a process"): each
  /// particle's w from diffusion and evaporation at its exposed area [m^2], its eps_s from its w
  /// by the drying law (eqs 5-6 with t / tau = (w0 - w) / (w0 - w_f)), a bond's eps_s the mean
  /// of its ends'. The field advances with the drying clock: T / updates of physical time per
  /// tau / updates of the clock, eps_s interpolated linearly between the solved states. Before
  /// the first step; the scatter sweep then runs (sweep_choice.cpp).
  void set_moisture(const MoistureParameters& p, const std::vector<double>& volume,
                    const std::vector<double>& exposed_area);
  /// Each water bond's own air-entry strain u_w* / l0 (eqs 10-12), in place of the two values
  /// air_entry_strain and kappa x it (the draw is the scene layer's). Before the first step.
  void set_air_entry(const std::vector<double>& strain);
  /// The water bond's suction from a retention curve (retention_curve.hpp) for the air-entry
  /// test (eqs 10-12): each particle's suction strain s(w_i) from its water content (the field's,
  /// or the drying clock's w(t) for all), a bond's the mean of its ends'; the force stays eq 9a.
  /// Before the first step; the scatter sweep then runs (sweep_choice.cpp).
  void set_suction_curve(const RetentionCurve& curve);
  /// Each particle's suction strain now (empty without a retention curve).
  const std::vector<double>& particle_suction() const { return particle_suction_; }
  bool has_moisture() const { return moisture_.has_value(); }
  const MoistureField* moisture() const { return moisture_ ? &*moisture_ : nullptr; }
  /// Each particle's water content now (the field interpolated as eps_s is), or the drying
  /// clock's w(t) for all without a field.
  std::vector<double> water_content() const;
  /// Each particle's shrinkage strain now (empty without a field).
  const std::vector<double>& particle_shrinkage() const { return particle_eps_s_; }
  const std::vector<double>& air_entry_strains() const { return bond_air_entry_; }

  // State access (numpy views in Python).
  std::vector<double>& position(int c) { return x_[c]; }
  std::vector<double>& velocity(int c) { return v_[c]; }
  const std::vector<double>& reference_position(int c) const { return x0_[c]; }
  const BondNetwork& bonds() const { return bonds_; }
  const Restraints& restraints() const { return restraints_; }
  const std::vector<Event>& events() const { return events_; }
  /// The parameters as given, with dt and drying.tau resolved (a Model built from them is the same).
  const ModelParameters& parameters() const { return p_; }
  int dim() const { return laws_.dim; }
  double dt() const { return p_.dt; }
  /// Durations in steps (parameters.hpp: step_counts): drying phase, relaxation, drying hold.
  std::int64_t drying_steps() const { return steps_.drying; }
  std::int64_t relax_steps() const { return steps_.relax; }
  std::int64_t hold_steps() const { return steps_.hold; }
  /// Whether the forces come from the gather sweep (else the block scatter; sweep_choice.cpp).
  bool gather_sweep_on() const { return gather_on_; }
  std::int64_t step() const { return step_; }
  double time() const { return step_ * p_.dt; }
  /// Time of the drying schedule: the physical time less the steps held after failures [s].
  double drying_time() const { return (step_ - held_steps_) * p_.dt; }
  std::int64_t held_steps() const { return held_steps_; }
  double particle_mass() const { return mass_; }
  double cell_volume() const { return cell_volume_; }
  std::size_t n_particles() const { return x_[0].size(); }
  std::size_t n_bonds() const { return bonds_.size(); }
  std::size_t count_broken_springs() const;
  std::size_t count_failed_water_bonds() const;
  /// Bytes held by all engine arrays (positions, velocities, bonds, CSR, caches, restraints).
  std::size_t bytes() const;
  std::string laws() const;  ///< which force laws this scene runs, e.g. "normal+shear+water"

 private:
  // integrator.cpp
  template <int D, bool Shear, bool Water, bool Check, bool Soft>
  void step_kernel(double eps_s);
  template <int D>
  void restrain(int q, const double* const* x, double a2, double* const* v);
  template <int D>
  bool restrain_four(int q, const double* const* x, double a2, double* const* v);
  void one_step();
  /// Throws NumericalInstability on a NaN velocity or one above d/4 per step.
  void check_velocities(const std::vector<double>* v) const;
  // failure_events.cpp
  void apply_failures();
  void hold_drying(std::size_t first_new_event);
  // forces.cpp
  template <int D>
  detail_::View<D> view(const std::vector<double>* x, const std::vector<double>& eps) const;
  template <int D, bool Shear, bool Water, bool Soft>
  void force_kernel(const std::vector<double>* x, double eps_s, std::vector<double>* f) const;
  void forces_at(const std::vector<double>* x, double eps_s, bool water,
                 std::vector<double>* f) const;
  void restraint_forces(const std::vector<double>* x, std::vector<double>* f) const;
  // diagnostics.cpp
  template <int D, bool Shear, bool Water, bool Soft>
  void stress_of(int p, std::vector<double>& sigma) const;
  // sweep_choice.cpp
  void prepare_sweep();
  /// Doubles per bond in a gather ring: g = F / r, or with shear the bond force itself.
  int ring_width() const { return laws_.shear ? laws_.dim : 1; }
  // moisture_step.cpp
  void update_suction();    // particle_suction_ from the drying clock's w (no field)
  void advance_moisture();  // the field to the drying clock, particle_eps_s_ with it
  void expose_crack_faces(std::size_t first_new_event);
  /// eps_s(t) on the drying clock (eqs 5-6), 0 without water bonds.
  double shrinkage_strain() const {
    return laws_.water ? p_.drying.shrinkage_strain(drying_time()) : 0.0;
  }

  Laws laws_;
  ModelParameters p_;
  StepCounts steps_;
  double mass_ = 0.0, cell_volume_ = 0.0, spacing_ = 0.0;
  int threads_ = 1;
  std::int64_t step_ = 0;
  std::int64_t held_steps_ = 0;  // steps in which the drying clock stood still
  std::int64_t hold_left_ = 0;   // steps of the current hold still to go
  std::vector<double> x0_[3], x_[3], v_[3];
  BondNetwork bonds_;
  std::vector<double> u_max_;  // largest elongation of each bond (softening law only)
  LocalStrainOperator strain_op_;
  std::vector<double> eps_;  // per-particle local strain (shear law only)
  Restraints restraints_;
  std::vector<Event> events_;
  std::vector<std::vector<std::pair<std::int32_t, EventKind>>> pending_;  // per thread
  std::vector<int> thread_ids_;
  std::vector<double> work_;  // bond forces of the step, dim x N (scatter sweep; else empty)
  std::vector<std::int32_t> restraint_order_;  // restraints by particle
  std::vector<std::int32_t> restraint_block_;  // their start per sweep block (n_blocks + 1)
  // 1: restraints q .. q + 3 (in restraint_order_) belong to four consecutive particles, are
  // stored consecutively and have one mask (restrain_four may run them as lanes)
  std::vector<std::uint8_t> restraint_lane_;
  // Water content as a field (set_moisture): the field at the last two solved clock times
  // k dtu and (k + 1) dtu and the particles' eps_s there; particle_eps_s_ is empty without one.
  std::optional<MoistureField> moisture_;
  std::vector<double> w_prev_, w_next_, eps_prev_, eps_next_, particle_eps_s_;
  std::int64_t moisture_k_ = 0;
  std::vector<double> bond_air_entry_;  // per-bond air-entry strain (set_air_entry), else empty
  std::optional<RetentionCurve> suction_curve_;  // set_suction_curve
  std::vector<double> particle_suction_;         // its suction strain per particle, else empty
  std::vector<double> suction_prev_, suction_next_;  // with a field: at the two solved states
  bool gather_on_ = false;                  // gather sweep (sweep_choice.cpp says where)
  GatherPlan gather_;                       // its plan
  std::vector<std::vector<double>> rings_;  // its bond quantities, one ring per thread
};

}  // namespace dlsm
