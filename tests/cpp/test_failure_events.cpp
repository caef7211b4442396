// Failure events (eqs 10-13) and the drying holds they start.
#include <gtest/gtest.h>

#include <set>

#include "cracking_drying.hpp"
#include "dlsm/model.hpp"

using namespace dlsm;

namespace {
Model cracking(double hold_steps) {
  auto L = hexagonal_lattice(0.04, 0.02, 0.001, 0.004);
  jitter(L, 0.2, 5);
  ModelParameters p = testing_::cracking_drying(L, true, 300);
  p.dt = 0.5 * Model(L, p, Restraints{}, {}).stable_dt();
  p.hold_duration = hold_steps * p.dt;
  Restraints r;
  for (std::size_t q = 0; q < L.n_particles(); q += 3) r.add(static_cast<int>(q), 200.0, 1.0, 3);
  return Model(L, p, r, testing_::cracking_weak_bonds(L));
}
}  // namespace

TEST(FailureEvents, SpringFailureTakesTheWaterBondWithIt) {
  Model m = cracking(0);
  m.advance(400);
  std::set<EventKind> kinds;
  for (const Event& e : m.events()) {
    kinds.insert(e.kind);
    const std::uint8_t s = m.bonds().state[e.bond];
    EXPECT_FALSE(s & kWaterIntact);  // either kind ends the suction
    if (e.kind == EventKind::spring_failure) EXPECT_FALSE(s & kSpringIntact);
  }
  EXPECT_EQ(kinds, (std::set<EventKind>{EventKind::water_bond_failure, EventKind::spring_failure}));
  EXPECT_EQ(m.held_steps(), 0);
}

TEST(FailureEvents, EachSpringFailureHoldsTheDryingClock) {
  Model m = cracking(5);
  ASSERT_EQ(m.hold_steps(), 5);
  std::int64_t last_failure = -100, expect_held = 0;
  for (int s = 0; s < 400; ++s) {
    const std::size_t before = m.events().size();
    m.advance(1);
    for (std::size_t e = before; e < m.events().size(); ++e)
      if (m.events()[e].kind == EventKind::spring_failure) last_failure = s;
    if (s - last_failure < 5) ++expect_held;
    ASSERT_EQ(m.held_steps(), expect_held) << "step " << s;
  }
  EXPECT_GT(m.held_steps(), 0);
  EXPECT_EQ(m.drying_time(), (m.step() - m.held_steps()) * m.dt());
}
