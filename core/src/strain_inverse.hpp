// A_p^-1 of the least-squares local strain (DLSM), per particle: the set-up of
// LocalStrainOperator, and again for both ends of every spring that breaks.
#pragma once
#include <vector>

#include "dlsm/bond_network.hpp"

namespace dlsm::detail_ {

/// A_p = sum_j X_pj X_pj^T over p's intact bonds (X = reference bond vector); writes A_p^-1 as
/// sym_size(D) components (xx, yy, [zz,] xy[, xz, yz]) into out, or zeros where A_p is singular
/// or badly conditioned (then p carries no strain; never NaN).
template <int D>
void invert_particle(int p, const std::vector<double>* x0, const BondNetwork& bn, double* out);

}  // namespace dlsm::detail_
