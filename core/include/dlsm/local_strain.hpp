// Least-squares local strain of each particle (the DLSM shear spring's input, DESIGN 3.3).
#pragma once
#include <cstdint>
#include <vector>

#include "dlsm/bond_network.hpp"

namespace dlsm {

/// Number of independent components of a symmetric dim x dim tensor, stored as
/// 2D: (xx, yy, xy); 3D: (xx, yy, zz, xy, xz, yz).
constexpr int sym_size(int dim) { return dim == 2 ? 3 : 6; }

/// A_i^-1 with A_i = sum_j X_ij X_ij^T over the intact bonds of i (X_ij = x0_j - x0_i).
/// Cached; recomputed only for particles whose bonds broke. A particle whose intact bonds do
/// not span the space well (lambda_min(A) < 0.2 lambda_max(A), e.g. fewer than dim independent directions)
/// gets a zero inverse, hence zero strain: never NaN.
class LocalStrainOperator {
 public:
  LocalStrainOperator() = default;
  LocalStrainOperator(int dim, const std::vector<double>* x0, const BondNetwork& bonds);
  /// Must be called for both ends of every bond whose spring breaks (Model::apply_failures):
  /// it recomputes A_p^-1 and whether p's work item may still run as vector lanes.
  void update_particle(int p, const BondNetwork& bonds);
  /// Strain eps_i = sym(G_i), G_i = (sum_j (u_j - u_i) X_ij^T) A_i^-1, into eps (N x sym_size).
  /// bonds: the network this operator was built from, with every spring failure since reported
  /// through update_particle (the vector lanes do not read the bond states).
  void compute(const std::vector<double>* x, const BondNetwork& bonds, std::vector<double>& eps,
               int threads) const;
  const std::vector<double>& inverse() const { return a_inv_; }
  /// Particles whose strain sums run as vector lanes now: same row pattern as the others of
  /// their work item and all bonds intact (the rest run one by one).
  std::size_t vector_particles() const;
  std::size_t bytes() const { return a_inv_.size() * 8 + item_start_.size() * 4 + item_kind_.size(); }
  std::size_t degenerate_count() const;

 private:
  void refresh_item(int it, const BondNetwork& bonds);
  int dim_ = 3;
  const std::vector<double>* x0_ = nullptr;
  std::vector<double> a_inv_;  // N x sym_size, symmetric
  // Work items of compute(), in particle order: item it covers item_start_[it] ..
  // item_start_[it + 1] - 1; kind bits say whether it may run as vector lanes (local_strain.cpp).
  std::vector<std::int32_t> item_start_;
  std::vector<std::uint8_t> item_kind_;
};

}  // namespace dlsm
