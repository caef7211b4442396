#include "dlsm/restraint.hpp"

#include <cmath>
#include <string>
#include <vector>

#include "dlsm/errors.hpp"

namespace dlsm {

void Restraints::add(std::int32_t p, double k, double cap, std::uint8_t m) {
  particle.push_back(p);
  stiffness.push_back(k);
  capacity.push_back(cap);
  mask.push_back(m);
  for (auto& a : anchor) a.push_back(0.0);
}

void Restraints::validate(std::size_t n_particles) const {
  std::vector<bool> seen(n_particles, false);
  for (std::size_t r = 0; r < size(); ++r) {
    const std::string who = "restraint of particle " + std::to_string(particle[r]);
    if (particle[r] < 0 || static_cast<std::size_t>(particle[r]) >= n_particles)
      throw_invalid(who + ": particle index", particle[r],
                    "0 <= index < " + std::to_string(n_particles));
    if (seen[particle[r]]) throw_invalid(who, particle[r], "each particle restrained once");
    seen[particle[r]] = true;
    require_range(who + ": stiffness (N/m)", stiffness[r], 0.0, INFINITY, true, false);
    if (!(capacity[r] >= 0.0)) throw_invalid(who + ": slip capacity (N)", capacity[r], ">= 0");
    if (mask[r] == 0 || mask[r] > 7) throw_invalid(who + ": component mask", int(mask[r]), "1..7");
  }
}

std::size_t Restraints::bytes() const { return size() * (4 + 8 + 8 + 1 + 3 * 8); }

}  // namespace dlsm
