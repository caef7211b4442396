// Which force sweep a model runs, and the restraint order each sweep applies them in. Both
// sweeps give the same bits (gather_sweep.hpp reproduces the scatter's order); the choice is
// speed only.
#include <algorithm>
#include <numeric>

#include "dlsm/model.hpp"
#include "lanes.hpp"

namespace dlsm {

void Model::prepare_sweep() {
  // The gather sweep where its plan fits the lattice. It keeps the bond quantities of about
  // two x-y layers in one ring per thread; with shear in 3D that is 3 doubles per bond, and the
  // gather is faster than the scatter only while the ring stays in a core's cache, so there it
  // runs only up to kMaxShearRing, the crossover (docs/performance.md, "How the force sweeps work").
  constexpr std::size_t kMaxShearRing = std::size_t(1) << 20;  // bytes per thread
  // The softening law (a per-bond history) runs the scatter sweep only: the gather's halo pass
  // computes some bonds twice, on two threads, and its lanes know only the brittle law.
  // So does drying as a process (a moisture field or per-bond air entry): the lanes know the
  // clock's one eps_s and the two-valued air entry only.
  gather_on_ = !laws_.softening && !moisture_ && bond_air_entry_.empty() && !suction_curve_ && GatherPlan::fits(bonds_);
  if (gather_on_) gather_ = GatherPlan(bonds_);
  if (gather_on_ && laws_.shear && laws_.dim == 3 &&
      gather_.ring_size(ring_width()) * 8 > kMaxShearRing) {
    gather_on_ = false;
    gather_ = GatherPlan();
  }
  // The scatter sweep needs the bond forces of the step; the gather keeps its own.
  work_.assign(gather_on_ ? 0 : n_particles() * laws_.dim, 0.0);
  // Restraints by particle, cut at the sweep blocks: each block applies its own after its forces.
  const int nb = bonds_.n_blocks();
  restraint_order_.resize(restraints_.size());
  std::iota(restraint_order_.begin(), restraint_order_.end(), 0);
  std::stable_sort(restraint_order_.begin(), restraint_order_.end(), [&](int a, int b) {
    return restraints_.particle[a] < restraints_.particle[b];
  });
  // Lane groups of restraints (each particle has at most one: Restraints::validate).
  const auto& rp = restraints_.particle;
  const int nq = static_cast<int>(restraints_.size());
  restraint_lane_.assign(nq, 0);
  constexpr int kLanes = lanes::kLanes;
  for (int q = 0; q + kLanes <= nq; ++q) {
    const int r0 = restraint_order_[q];
    bool same = true;
    for (int t = 1; t < kLanes && same; ++t) {
      const int r = restraint_order_[q + t];
      same = r == r0 + t && rp[r] == rp[r0] + t && restraints_.mask[r] == restraints_.mask[r0];
    }
    restraint_lane_[q] = same;
  }
  restraint_block_.assign(nb + 1, 0);
  for (std::size_t r = 0; r < restraints_.size(); ++r)
    ++restraint_block_[restraints_.particle[r] / bonds_.block + 1];
  std::partial_sum(restraint_block_.begin(), restraint_block_.end(), restraint_block_.begin());
}

}  // namespace dlsm
