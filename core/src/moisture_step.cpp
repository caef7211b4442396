// The Model's side of the moisture field (model.hpp: set_moisture, set_air_entry): the field
// follows the drying clock, and each particle's shrinkage strain follows its water content.
#include <algorithm>
#include <cmath>

#include "dlsm/model.hpp"

namespace dlsm {

namespace {
/// eps_s of water content w: the drying law (eqs 5-6) at the clock time where the uniform
/// schedule has that w, t / tau = (w0 - w) / (w0 - w_f), held at 0 and tau beyond.
void shrinkage_of(const DryingSchedule& d, const std::vector<double>& w, std::vector<double>* eps) {
  eps->resize(w.size());
  for (std::size_t i = 0; i < w.size(); ++i)
    (*eps)[i] = d.shrinkage_strain(d.tau * (d.w0 - w[i]) / (d.w0 - d.w_final));
}

/// Whether the bond from i to j of a 3D lattice of spacing d is axial (one reference component
/// above d / 2; a face diagonal has two): within a jitter of 0.25 d.
bool axial_bond(const std::vector<double> (&x0)[3], std::int32_t i, std::int32_t j, double d) {
  int along = 0;
  for (int c = 0; c < 3; ++c) along += std::abs(x0[c][j] - x0[c][i]) > 0.5 * d;
  return along == 1;
}

}  // namespace

void Model::set_moisture(const MoistureParameters& p, const std::vector<double>& volume,
                         const std::vector<double>& exposed_area) {
  if (!laws_.water) throw InvalidParameter("Model.set_moisture: the moisture field needs water bonds");
  if (step_ != 0) throw_invalid("Model.set_moisture: step", step_, "0 (before the first step)");
  if (laws_.dim == 3) {
    // The cubic lattice's axial bonds carry the moisture, as the faces of cubic finite volumes
    // (conductance D d, S = 6 d^2): with its face diagonals too, a layer at a sealed face (top,
    // base) lost the in-plane flux of its missing diagonals (0.8 D there), and a plate of two
    // layers, with no fully bonded particle, took S from 13-bond particles (1.43 D).
    std::vector<std::uint8_t> axial(bonds_.size(), 0);
    for (std::size_t b = 0; b < bonds_.size(); ++b) axial[b] = axial_bond(x0_, bonds_.i[b], bonds_.j[b], spacing_);
    moisture_.emplace(p, laws_.dim, bonds_, volume, exposed_area, p_.drying.w0, p_.drying.w_final, &axial,
                      6.0 * spacing_ * spacing_);
  } else {
    moisture_.emplace(p, laws_.dim, bonds_, volume, exposed_area, p_.drying.w0, p_.drying.w_final);
  }
  moisture_k_ = 0;
  w_prev_ = moisture_->water();
  moisture_->step(p.duration / p.updates);
  w_next_ = moisture_->water();
  shrinkage_of(p_.drying, w_prev_, &eps_prev_);
  shrinkage_of(p_.drying, w_next_, &eps_next_);
  particle_eps_s_ = eps_prev_;
  if (suction_curve_) {
    suction_curve_->suction_strains(w_prev_, &suction_prev_);
    suction_curve_->suction_strains(w_next_, &suction_next_);
    particle_suction_ = suction_prev_;
  }
  prepare_sweep();
  set_threads(threads_);
}

void Model::set_air_entry(const std::vector<double>& strain) {
  if (!laws_.water) throw InvalidParameter("Model.set_air_entry: air entry needs water bonds");
  if (step_ != 0) throw_invalid("Model.set_air_entry: step", step_, "0 (before the first step)");
  if (strain.size() != bonds_.size()) throw_invalid("Model.set_air_entry: entries", strain.size(), "one per bond");
  for (double s : strain) require_range("Model.set_air_entry: air-entry strain", s, 0.0, INFINITY);
  bond_air_entry_ = strain;
  prepare_sweep();
  set_threads(threads_);
}

void Model::set_suction_curve(const RetentionCurve& curve) {
  if (!laws_.water) throw InvalidParameter("Model.set_suction_curve: the suction curve needs water bonds");
  if (step_ != 0) throw_invalid("Model.set_suction_curve: step", step_, "0 (before the first step)");
  curve.validate();
  suction_curve_ = curve;
  if (moisture_) {
    curve.suction_strains(w_prev_, &suction_prev_);
    curve.suction_strains(w_next_, &suction_next_);
    particle_suction_ = suction_prev_;
  } else {
    update_suction();
  }
  prepare_sweep();
  set_threads(threads_);
}

void Model::update_suction() {
  // The whole body dries at once: one suction for all. (With a field, advance_moisture
  // interpolates each particle's between the solved states, as it does eps_s.)
  particle_suction_.assign(n_particles(), suction_curve_->suction_strain(p_.drying.water_content(drying_time())));
}

void Model::advance_moisture() {
  // Clock time per solved state dtu = tau / updates; state k is the field at k dtu.
  const MoistureParameters& mp = moisture_->parameters();
  const double tau = p_.drying.tau, dtu = tau / mp.updates;
  const double t = std::min(drying_time(), tau);
  const std::int64_t k = std::min<std::int64_t>(static_cast<std::int64_t>(t / dtu), mp.updates);
  while (moisture_k_ < k) {
    ++moisture_k_;
    w_prev_.swap(w_next_);
    eps_prev_.swap(eps_next_);
    suction_prev_.swap(suction_next_);
    if (moisture_k_ < mp.updates) {
      moisture_->step(mp.duration / mp.updates);
      w_next_ = moisture_->water();
      shrinkage_of(p_.drying, w_next_, &eps_next_);
      if (suction_curve_) suction_curve_->suction_strains(w_next_, &suction_next_);
    } else {
      w_next_ = w_prev_;
      eps_next_ = eps_prev_;
      suction_next_ = suction_prev_;
    }
  }
  const double s = std::min(std::max(t / dtu - static_cast<double>(k), 0.0), 1.0);
  for (std::size_t i = 0; i < particle_eps_s_.size(); ++i)
    particle_eps_s_[i] = eps_prev_[i] + s * (eps_next_[i] - eps_prev_[i]);
  for (std::size_t i = 0; i < particle_suction_.size(); ++i) {
    const double a = suction_prev_[i], b = suction_next_[i];
    // Where a solved state is at or past w_r (inf), the curve at the interpolated w instead
    // (inf - inf is NaN, and inf would drain the bond before its water content gets there).
    particle_suction_[i] = std::isinf(a) || std::isinf(b)
                               ? suction_curve_->suction_strain(w_prev_[i] + s * (w_next_[i] - w_prev_[i]))
                               : a + s * (b - a);
  }
}

void Model::expose_crack_faces(std::size_t first_new_event) {
  // A failed spring opens, at each end, the Voronoi facet between its particles: a crack is the
  // union of the facets of its cut bonds, zigzag included. On the hexagonal plan view (V_i =
  // sqrt(3) / 2 d^2 h) the facet is d h / sqrt(3) = (2 / 3) V_i / l0; on the cubic lattice an
  // axial bond's is d^2 = V_i / l0, and a face diagonal has none (the cubes meet at an edge), so
  // a plane crack exposes its two faces once. (Before 2026-12-25 every cut bond exposed
  // V_i / l0: 1.5-2 times the faces in 2D, about 3.4-3.8 times in 3D.)
  const std::vector<double>& vol = moisture_->volume();
  for (std::size_t e = first_new_event; e < events_.size(); ++e) {
    if (events_[e].kind != EventKind::spring_failure) continue;
    const std::int32_t b = events_[e].bond, i = bonds_.i[b], j = bonds_.j[b];
    const double share = laws_.dim == 2 ? 2.0 / 3.0 : axial_bond(x0_, i, j, spacing_) ? 1.0 : 0.0;
    if (share == 0.0) continue;
    const double l0 = bonds_.l0[b];
    moisture_->expose(i, share * vol[i] / l0);
    moisture_->expose(j, share * vol[j] / l0);
  }
}

std::vector<double> Model::water_content() const {
  if (!moisture_) return std::vector<double>(n_particles(), p_.drying.water_content(drying_time()));
  const double tau = p_.drying.tau, dtu = tau / moisture_->parameters().updates;
  const double t = std::min(drying_time(), tau);
  const double s = std::min(std::max(t / dtu - static_cast<double>(moisture_k_), 0.0), 1.0);
  std::vector<double> w(w_prev_.size());
  for (std::size_t i = 0; i < w.size(); ++i) w[i] = w_prev_[i] + s * (w_next_[i] - w_prev_[i]);
  return w;
}

}  // namespace dlsm
