// Errors raised by the engine. Invariants are checked once, in constructors, and reported
// with the parameter name, its value and the allowed range (mapped to ValueError in Python).
#pragma once
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

namespace dlsm {

/// A parameter outside its valid range. The message names the parameter, its value and the range.
class InvalidParameter : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/// The simulation went numerically wrong (NaN, runaway motion, step above the stability limit).
class NumericalInstability : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <class T>
[[noreturn]] inline void throw_invalid(const std::string& name, const T& value,
                                       const std::string& allowed) {
  std::ostringstream os;
  os << name << " = " << value << " is invalid: allowed " << allowed;
  throw InvalidParameter(os.str());
}

/// Check lo < value < hi (open interval) or lo <= value <= hi with closed = true.
inline void require_range(const std::string& name, double value, double lo, double hi,
                          bool closed_lo = false, bool closed_hi = false) {
  bool ok = (closed_lo ? value >= lo : value > lo) && (closed_hi ? value <= hi : value < hi);
  if (!ok || value != value) {
    std::ostringstream range;
    range << (closed_lo ? "[" : "(") << lo << ", " << hi << (closed_hi ? "]" : ")");
    throw_invalid(name, value, range.str());
  }
}

/// The value of a double parameter that was never set.
inline constexpr double kUnset = std::numeric_limits<double>::quiet_NaN();
/// The value of a step count that was never set.
inline constexpr std::int64_t kUnsetSteps = std::numeric_limits<std::int64_t>::min();

inline bool is_set(double v) { return v == v; }
inline bool is_set(std::int64_t n) { return n != kUnsetSteps; }

/// Refuse an unset value, naming it.
template <class T>
inline void require_set(const std::string& name, const T& value) {
  if (!is_set(value)) throw InvalidParameter(name + " is not set: the engine has no defaults");
}

}  // namespace dlsm
