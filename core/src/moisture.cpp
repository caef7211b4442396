// The moisture field's implicit step (moisture.hpp). Eigen's SimplicialLDLT factorises the
// symmetric positive definite matrix M + dt (K + H) once per step length and exposure, and each
// step is then two triangular solves. Built without Eigen's vectorisation, as strain_inverse.cpp
// is (core/CMakeLists.txt): the same bits on every instruction set.
#define EIGEN_DONT_VECTORIZE
#include "dlsm/moisture.hpp"

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <algorithm>
#include <cmath>

namespace dlsm {

struct MoistureField::Solver {
  Eigen::SparseMatrix<double> A;
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  bool analysed = false;
};

void MoistureParameters::validate() const {
  require_set("MoistureParameters.diffusivity (D, m^2/s)", diffusivity);
  require_range("MoistureParameters.diffusivity (D, m^2/s)", diffusivity, 0.0, INFINITY, true);
  require_set("MoistureParameters.evaporation_rate (E0, m/s)", evaporation_rate);
  require_range("MoistureParameters.evaporation_rate (E0, m/s)", evaporation_rate, 0.0, INFINITY, true);
  require_set("MoistureParameters.water_per_solid (rho_w / rho_d)", water_per_solid);
  require_range("MoistureParameters.water_per_solid (rho_w / rho_d)", water_per_solid, 0.0, INFINITY);
  require_set("MoistureParameters.duration (T, s)", duration);
  require_range("MoistureParameters.duration (T, s)", duration, 0.0, INFINITY);
  require_set("MoistureParameters.updates", updates);
  if (updates < 1) throw_invalid("MoistureParameters.updates", updates, ">= 1");
}

MoistureField::MoistureField(const MoistureParameters& p, int dim, const BondNetwork& bonds,
                             std::vector<double> volume, std::vector<double> exposed_area,
                             double w0, double w_final, const std::vector<std::uint8_t>* conducts,
                             double second_moment)
    : p_(p), volume_(std::move(volume)), area_(std::move(exposed_area)), w0_(w0), wf_(w_final),
      solver_(std::make_unique<Solver>()) {
  p_.validate();
  const std::size_t n = bonds.n_particles();
  if (volume_.size() != n) throw_invalid("moisture field: volume entries", volume_.size(), "one per particle");
  if (area_.size() != n) throw_invalid("moisture field: exposed_area entries", area_.size(), "one per particle");
  for (double v : volume_) require_range("moisture field: particle volume (m^3)", v, 0.0, INFINITY);
  for (double a : area_) require_range("moisture field: exposed area (m^2)", a, 0.0, INFINITY, true);
  if (!(w0 > w_final)) throw_invalid("moisture field: w0 - w_final", w0 - w_final, "> 0");
  // S = sum of l0^2 over a fully bonded particle's bonds (the mean over the particles with the
  // most bonds): an isotropic lattice has sum_j l l^T = (S / dim) I there, so
  // sum_j c_ij (w_j - w_i) = V D lap(w) to second order with c_ij = dim D (V_i + V_j) / S.
  // One S for all: at a surface the missing bonds carry no flux (sealed), as a finite volume's,
  // as long as no bond that remains at a sealed plane face carries flux along it that a
  // removed one would have shared (the caller's choice of conducting bonds: the 3D lattice's
  // axial bonds, not its face diagonals).
  if (conducts && conducts->size() != bonds.size())
    throw_invalid("moisture field: conducts entries", conducts->size(), "one per bond");
  for (std::size_t b = 0; b < bonds.size(); ++b)
    if (!conducts || (*conducts)[b]) { bi_.push_back(bonds.i[b]); bj_.push_back(bonds.j[b]); }
  double s_ref = second_moment;
  if (!(s_ref > 0.0)) {
    std::vector<double> S(n, 0.0);
    std::vector<int> count(n, 0);
    for (std::size_t b = 0; b < bonds.size(); ++b) {
      if (conducts && !(*conducts)[b]) continue;
      const double l2 = bonds.l0[b] * bonds.l0[b];
      S[bonds.i[b]] += l2; S[bonds.j[b]] += l2;
      ++count[bonds.i[b]]; ++count[bonds.j[b]];
    }
    const int most = n ? *std::max_element(count.begin(), count.end()) : 0;
    if (most == 0) throw InvalidParameter("moisture field: the lattice has no bonds");
    double s_sum = 0.0;
    int s_n = 0;
    for (std::size_t i = 0; i < n; ++i)
      if (count[i] == most) { s_sum += S[i]; ++s_n; }
    s_ref = s_sum / s_n;
  }
  if (bi_.empty()) throw InvalidParameter("moisture field: no bond conducts moisture");
  conductance_.resize(bi_.size());
  for (std::size_t b = 0; b < bi_.size(); ++b)
    conductance_[b] = dim * p_.diffusivity * (volume_[bi_[b]] + volume_[bj_[b]]) / s_ref;
  w_.assign(n, w0);
}

MoistureField::MoistureField(const MoistureField& o)
    : p_(o.p_), volume_(o.volume_), area_(o.area_), w_(o.w_), bi_(o.bi_), bj_(o.bj_),
      conductance_(o.conductance_), w0_(o.w0_), wf_(o.wf_), evaporated_(o.evaporated_),
      solver_(std::make_unique<Solver>()) {}  // factorised again on its first step

MoistureField::~MoistureField() = default;

void MoistureField::expose(std::int32_t p, double area) {
  area_[p] += area;
  factored_dt_ = -1.0;  // H changed (linear law): factorise again
}

double MoistureField::water_volume() const {
  double s = 0.0;
  for (std::size_t i = 0; i < w_.size(); ++i) s += volume_[i] * w_[i];
  return s;
}

void MoistureField::assemble() {
  const int n = static_cast<int>(w_.size());
  const double dt = factored_dt_;
  const double h = p_.law == EvaporationLaw::linear ? p_.water_per_solid * p_.evaporation_rate / (w0_ - wf_) : 0.0;
  std::vector<Eigen::Triplet<double>> t;
  t.reserve(n + 3 * conductance_.size());
  std::vector<double> diag(n);
  for (int i = 0; i < n; ++i) diag[i] = volume_[i] + dt * h * area_[i];
  for (std::size_t b = 0; b < conductance_.size(); ++b) {
    const double c = dt * conductance_[b];
    diag[bi_[b]] += c;
    diag[bj_[b]] += c;
    // Lower triangle only (SimplicialLDLT reads the lower part): row max, column min.
    t.emplace_back(bj_[b], bi_[b], -c);
  }
  for (int i = 0; i < n; ++i) t.emplace_back(i, i, diag[i]);
  Solver& s = *solver_;
  s.A.resize(n, n);
  s.A.setFromTriplets(t.begin(), t.end());
  if (!s.analysed) { s.ldlt.analyzePattern(s.A); s.analysed = true; }
  s.ldlt.factorize(s.A);
  if (s.ldlt.info() != Eigen::Success)
    throw InvalidParameter("moisture field: the implicit step's matrix could not be factorised");
}

void MoistureField::step(double dt) {
  require_range("moisture field: step (s)", dt, 0.0, INFINITY);
  if (dt != factored_dt_) { factored_dt_ = dt; assemble(); }
  const int n = static_cast<int>(w_.size());
  const double r = p_.water_per_solid, E0 = p_.evaporation_rate;
  const bool linear = p_.law == EvaporationLaw::linear;
  const double h = linear ? r * E0 / (w0_ - wf_) : 0.0;
  Eigen::VectorXd rhs(n);
  for (int i = 0; i < n; ++i)
    rhs[i] = volume_[i] * w_[i] + (linear ? dt * h * area_[i] * wf_ : -dt * r * E0 * area_[i]);
  const Eigen::VectorXd w = solver_->ldlt.solve(rhs);
  // The flux out over the step, at the new state (implicit): what the solve took out.
  double out = 0.0;
  for (int i = 0; i < n; ++i) {
    out += linear ? dt * h * area_[i] * (w[i] - wf_) : dt * r * E0 * area_[i];
    w_[i] = w[i];
  }
  evaporated_ += out;
}

}  // namespace dlsm
