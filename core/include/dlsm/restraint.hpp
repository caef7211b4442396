// Base and wall restraint: elastic-perfectly plastic tangential springs to the initial position.
#pragma once
#include <cstdint>
#include <vector>

namespace dlsm {

/// A restrained particle p is tied to an anchor (initially its own x0) by a spring of stiffness
/// k [N/m] acting on the displacement components in `mask` (bit c = axis c). When the spring force
/// exceeds `capacity` [N] the anchor slides so that |f| = capacity (return mapping: slip).
struct Restraints {
  std::vector<std::int32_t> particle;
  std::vector<double> stiffness;   ///< [N/m]
  std::vector<double> capacity;    ///< [N]; infinity = never slips
  std::vector<std::uint8_t> mask;  ///< components acted on
  std::vector<double> anchor[3];   ///< anchor displacement from x0 [m]

  std::size_t size() const { return particle.size(); }
  void validate(std::size_t n_particles) const;
  void add(std::int32_t p, double k, double cap, std::uint8_t mask);
  std::size_t bytes() const;
};

}  // namespace dlsm
