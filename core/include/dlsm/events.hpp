// Failure events: what failed, when, and at which water content.
#pragma once
#include <cstdint>

namespace dlsm {

enum class EventKind : std::int8_t {
  water_bond_failure = 1,  ///< air entry (eqs 10-12): the water bond stops acting
  spring_failure = 2,      ///< tension failure (eq 13): the spring breaks, its water bond too
};

/// One failure event.
struct Event {
  std::int64_t step;
  double t;  ///< physical time [s]
  double w;  ///< water content on the drying clock
  std::int32_t bond;
  EventKind kind;
};

}  // namespace dlsm
