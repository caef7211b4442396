#include "dlsm/local_strain.hpp"

#include "lanes.hpp"
#include "strain_inverse.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>

namespace dlsm {

namespace {

using detail_::strain_from_sum;

// (Tried: AVX2 over the 3 columns or over 4 half-bonds; both slower than this scalar loop.)
/// H_p = sum_j (u_j - u_p) X_pj^T over the intact bonds of p, each element summed in row order.
template <int D>
inline void strain_sum_scalar(int p, const double* const* x0, const double* const* x,
                              const std::int32_t* row, const std::int32_t* nbr,
                              const std::int32_t* bond, const std::uint8_t* state,
                              double H[D][D]) {
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) H[a][b] = 0.0;
  for (int k = row[p]; k < row[p + 1]; ++k) {
    if (!(state[bond[k]] & kSpringIntact)) continue;
    const int j = nbr[k];
    double X[D], du[D];
    for (int c = 0; c < D; ++c) {
      X[c] = x0[c][j] - x0[c][p];
      du[c] = (x[c][j] - x[c][p]) - X[c];
    }
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) H[a][b] += du[a] * X[b];
  }
}

using lanes::kLanes;
using lanes::Lanes;
using lanes::load;
constexpr std::uint8_t kUniformRows = 1;  // item kind bits: topology allows the vector path,
constexpr std::uint8_t kAllIntact = 2;    // and every bond of its particles is intact

/// strain_sum_scalar of a vector item: kLanes consecutive particles whose CSR rows have the same
/// length and the same neighbour offsets (nbr - p), with every bond intact (the uncracked lattice
/// interior). Each sum runs as one vector, lane l = particle p + l, in the same row order and
/// with the same operations as the scalar loop: the results are bitwise equal (tests/cpp:
/// LocalStrain*). An item runs particle by particle (scalar) once one of its bonds has broken.
template <int D>
inline void strain_sum_lanes(int p, const double* const* x0, const double* const* x,
                             const std::int32_t* row, const std::int32_t* nbr,
                             double H[D][D][kLanes]) {
  Lanes h[D][D] = {};
  Lanes xp[D], x0p[D];
  for (int c = 0; c < D; ++c) { xp[c] = load(x[c] + p); x0p[c] = load(x0[c] + p); }
  for (int k = row[p]; k < row[p + 1]; ++k) {
    const int j = nbr[k];  // lane l's neighbour is j + l
    Lanes X[D], du[D];
    for (int c = 0; c < D; ++c) {
      X[c] = load(x0[c] + j) - x0p[c];
      du[c] = (load(x[c] + j) - xp[c]) - X[c];
    }
    for (int a = 0; a < D; ++a)
      for (int b = 0; b < D; ++b) h[a][b] += du[a] * X[b];
  }
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b)
      for (int l = 0; l < kLanes; ++l) H[a][b][l] = h[a][b][l];
}

template <int D>
void strain_all(const std::vector<double>* x0v, const std::vector<double>* xv, const BondNetwork& bn,
                const std::vector<double>& a_inv, const std::vector<std::int32_t>& item_start,
                const std::vector<std::uint8_t>& item_kind, std::vector<double>& eps,
                int threads) {
  constexpr int S = sym_size(D);
  const int n = static_cast<int>(x0v[0].size());
  eps.resize(static_cast<std::size_t>(n) * S);
  // Raw pointers: the eps stores then cannot alias the inputs (no reloads in the loop).
  const double* x0[D];
  const double* x[D];
  for (int c = 0; c < D; ++c) { x0[c] = x0v[c].data(); x[c] = xv[c].data(); }
  const std::int32_t *row = bn.row.data(), *nbr = bn.nbr.data(), *bond = bn.bond.data();
  const std::uint8_t* state = bn.state.data();
  const double* ainv = a_inv.data();
  double* eout = eps.data();
  const int items = static_cast<int>(item_kind.size());
#pragma omp parallel for schedule(static) num_threads(threads)
  for (int it = 0; it < items; ++it) {
    const int p0 = item_start[it], p1 = item_start[it + 1];
    if (item_kind[it] == (kUniformRows | kAllIntact)) {
      double Hl[D][D][kLanes];
      strain_sum_lanes<D>(p0, x0, x, row, nbr, Hl);
      for (int l = 0; l < kLanes; ++l) {
        double H[D][D];
        for (int a = 0; a < D; ++a)
          for (int b = 0; b < D; ++b) H[a][b] = Hl[a][b][l];
        const int p = p0 + l;
        strain_from_sum<D>(H, ainv + std::size_t(p) * S, eout + std::size_t(p) * S);
      }
    } else {
      for (int p = p0; p < p1; ++p) {
        double H[D][D];  // sum_j (u_j - u_i) X_ij^T
        strain_sum_scalar<D>(p, x0, x, row, nbr, bond, state, H);
        strain_from_sum<D>(H, ainv + std::size_t(p) * S, eout + std::size_t(p) * S);
      }
    }
  }
}

}  // namespace

LocalStrainOperator::LocalStrainOperator(int dim, const std::vector<double>* x0,
                                         const BondNetwork& bonds)
    : dim_(dim), x0_(x0) {
  const std::size_t n = x0[0].size();
  a_inv_.assign(n * sym_size(dim), 0.0);
  for (std::size_t p = 0; p < n; ++p) update_particle(static_cast<int>(p), bonds);
  // Work items in particle order: a vector item where kLanes particles from p on share one row
  // pattern (length and offsets), else one particle.
  const auto& row = bonds.row;
  const auto& nbr = bonds.nbr;
  const auto same_rows = [&](int p, int q) {
    if (row[q + 1] - row[q] != row[p + 1] - row[p]) return false;
    for (int k = 0; k < row[p + 1] - row[p]; ++k)
      if (nbr[row[q] + k] - q != nbr[row[p] + k] - p) return false;
    return true;
  };
  item_start_.clear();
  item_kind_.clear();
  for (int p = 0; p < static_cast<int>(n);) {
    bool vec = p + kLanes <= static_cast<int>(n);
    for (int l = 1; l < kLanes && vec; ++l) vec = same_rows(p, p + l);
    item_start_.push_back(p);
    item_kind_.push_back(vec ? kUniformRows : 0);
    p += vec ? kLanes : 1;
  }
  item_start_.push_back(static_cast<std::int32_t>(n));
  for (std::size_t it = 0; it < item_kind_.size(); ++it) refresh_item(static_cast<int>(it), bonds);
}

void LocalStrainOperator::update_particle(int p, const BondNetwork& bonds) {
  double* out = &a_inv_[static_cast<std::size_t>(p) * sym_size(dim_)];
  if (dim_ == 2) detail_::invert_particle<2>(p, x0_, bonds, out);
  else detail_::invert_particle<3>(p, x0_, bonds, out);
  if (!item_kind_.empty()) {
    const auto it = std::upper_bound(item_start_.begin(), item_start_.end(), p) - 1;
    refresh_item(static_cast<int>(it - item_start_.begin()), bonds);
  }
}

void LocalStrainOperator::refresh_item(int it, const BondNetwork& bonds) {
  bool intact = true;
  for (int k = bonds.row[item_start_[it]]; k < bonds.row[item_start_[it + 1]] && intact; ++k)
    intact = bonds.state[bonds.bond[k]] & kSpringIntact;
  item_kind_[it] = (item_kind_[it] & kUniformRows) | (intact ? kAllIntact : 0);
}

void LocalStrainOperator::compute(const std::vector<double>* x, const BondNetwork& bonds,
                                  std::vector<double>& eps, int threads) const {
  if (dim_ == 2) strain_all<2>(x0_, x, bonds, a_inv_, item_start_, item_kind_, eps, threads);
  else strain_all<3>(x0_, x, bonds, a_inv_, item_start_, item_kind_, eps, threads);
}

std::size_t LocalStrainOperator::degenerate_count() const {
  const int S = sym_size(dim_);
  std::size_t n = 0;
  for (std::size_t p = 0; p < a_inv_.size() / S; ++p) n += (a_inv_[p * S] == 0.0);
  return n;
}

std::size_t LocalStrainOperator::vector_particles() const {
  std::size_t n = 0;
  for (std::size_t it = 0; it < item_kind_.size(); ++it)
    if (item_kind_[it] == (kUniformRows | kAllIntact)) n += item_start_[it + 1] - item_start_[it];
  return n;
}

}  // namespace dlsm
