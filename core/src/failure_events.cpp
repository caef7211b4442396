// Failure events and the drying holds they start: the bonds the sweep found failing this step
// change state after it, in bond order, whatever thread found them.
#include <algorithm>

#include "dlsm/model.hpp"

namespace dlsm {

void Model::apply_failures() {
  std::vector<std::pair<std::int32_t, EventKind>> all;
  for (auto& p : pending_) { all.insert(all.end(), p.begin(), p.end()); p.clear(); }
  if (all.empty()) return;
  std::sort(all.begin(), all.end());
  const double t = time();
  const double w = laws_.water ? p_.drying.water_content(drying_time()) : 0.0;
  for (const auto& [b, kind] : all) {
    events_.push_back({step_, t, w, b, kind});
    if (kind == EventKind::water_bond_failure) {  // air entry (eqs 10-12)
      bonds_.state[b] &= ~kWaterIntact;
    } else {  // spring failure (eq 13)
      // The crack takes the water bond with it (no event: C7 asks whether it had failed first).
      bonds_.state[b] &= ~(kSpringIntact | kWaterIntact);
      if (laws_.shear) {
        strain_op_.update_particle(bonds_.i[b], bonds_);
        strain_op_.update_particle(bonds_.j[b], bonds_);
      }
    }
  }
}

void Model::hold_drying(std::size_t first_new_event) {
  // Adaptive quasi-static drying: a spring failure in this step (re)starts a hold of
  // hold_steps steps, during which the drying clock stands still.
  if (steps_.hold == 0) return;
  for (std::size_t e = first_new_event; e < events_.size(); ++e)
    if (events_[e].kind == EventKind::spring_failure) hold_left_ = steps_.hold;
  if (hold_left_ > 0) { --hold_left_; ++held_steps_; }
}

}  // namespace dlsm
