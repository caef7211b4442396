// The Model's set-up: validated parameters, particles and bonds, the sweep, the time step and
// the step counts of the durations. The step itself is in integrator.cpp.
#include "dlsm/model.hpp"

#include <cmath>
#include <sstream>

#include "dlsm/errors.hpp"
#include "parallel.hpp"

namespace dlsm {

Model::Model(const Lattice& lattice, const ModelParameters& params, const Restraints& restraints,
             const std::vector<std::int32_t>& weak_bonds)
    : p_(params), restraints_(restraints) {
  if (lattice.dim != 2 && lattice.dim != 3) throw_invalid("lattice dimension", lattice.dim, "2 or 3");
  const std::size_t n = lattice.n_particles();
  if (n < 2) throw_invalid("number of particles", n, "at least 2");
  validate(p_);
  laws_ = Laws{lattice.dim, p_.k_s != 0.0, *p_.water_bonds, *p_.spring_failure};
  laws_.softening = laws_.failure && *p_.failure_law == FailureLaw::softening;
  restraints_.validate(n);

  cell_volume_ = lattice.volume / n;
  mass_ = p_.density * cell_volume_;
  spacing_ = lattice.spacing;
  for (int c = 0; c < 3; ++c) {
    x0_[c] = lattice.x0[c];
    x_[c] = lattice.x0[c];
    v_[c].assign(laws_.dim > c ? n : 0, 0.0);
    if (c >= laws_.dim) { x0_[c].clear(); x_[c].clear(); }
  }
  bonds_ = BondNetwork(lattice, laws_.water);
  for (std::int32_t b : weak_bonds) {
    if (b < 0 || static_cast<std::size_t>(b) >= bonds_.size())
      throw_invalid("weak bond index", b, "0 <= index < n_bonds");
    bonds_.state[b] |= kWeak;
  }
  if (laws_.softening) u_max_.assign(bonds_.size(), 0.0);
  if (laws_.shear) strain_op_ = LocalStrainOperator(laws_.dim, x0_, bonds_);
  prepare_sweep();
  set_threads(omp_get_max_threads());

  // The time step: central differences are stable for dt <= 2 / omega_max (stable_step.cpp).
  const double dt_crit = stable_dt();
  if (p_.dt == 0.0) {
    p_.dt = p_.dt_safety * dt_crit;
  } else if (p_.dt > dt_crit) {
    std::ostringstream os;
    os << "ModelParameters.dt = " << p_.dt << " s is above the stability limit 2/omega_max = "
       << dt_crit << " s of this lattice (explicit central differences diverge): allowed (0, "
       << dt_crit << "]; or 0 for ModelParameters.dt_safety x the limit";
    throw InvalidParameter(os.str());
  }
  // The durations in steps, and tau of the drying law (eqs 5-6) in seconds.
  steps_ = step_counts(p_, p_.dt);
  const double tau =
      is_set(p_.drying_duration) ? p_.drying_duration : p_.drying_steps * p_.dt;
  if (is_set(p_.drying.tau) && p_.drying.tau != tau) {
    std::ostringstream os;
    os << "ModelParameters.drying.tau = " << p_.drying.tau << " s differs from the drying "
       << "duration " << tau << " s: leave it unset (the Model sets it from "
       << "ModelParameters.drying_duration or drying_steps)";
    throw InvalidParameter(os.str());
  }
  p_.drying.tau = tau;
  if (laws_.water) p_.drying.validate();
}

void Model::set_threads(int n) {
  if (n < 1 || n > 1024) throw_invalid("threads", n, "1..1024");
  threads_ = n;
  pending_.assign(n, {});
  // One ring of bond quantities per thread (gather sweep).
  rings_.assign(gather_on_ ? n : 0, std::vector<double>(gather_.ring_size(ring_width()), 0.0));
}

std::size_t Model::bytes() const {
  std::size_t b = bonds_.bytes() + restraints_.bytes() + eps_.size() * 8 + work_.size() * 8 +
                  u_max_.size() * 8 +
                  (restraint_order_.size() + restraint_block_.size()) * 4 + restraint_lane_.size() +
                  strain_op_.bytes() + events_.size() * sizeof(Event) + gather_.bytes() +
                  (w_prev_.size() + w_next_.size() + eps_prev_.size() + eps_next_.size() +
                   particle_eps_s_.size() + bond_air_entry_.size() + particle_suction_.size() +
                   suction_prev_.size() + suction_next_.size()) * 8;
  for (const auto& r : rings_) b += r.size() * 8;
  for (int c = 0; c < 3; ++c) b += (x0_[c].size() + x_[c].size() + v_[c].size()) * 8;
  return b;
}

std::string Model::laws() const {
  std::string s = "normal";
  if (laws_.shear) s += "+shear";
  if (laws_.water) s += "+water";
  if (laws_.failure) s += laws_.softening ? "+softening" : "+failure";
  if (restraints_.size()) s += "+restraint";
  if (moisture_) s += "+moisture";
  if (!bond_air_entry_.empty()) s += "+air_entry_draw";
  if (suction_curve_) s += "+suction_curve";
  return s;
}

}  // namespace dlsm
