// The engine's inputs: every value explicit (an unset one is refused, naming it), engine names
// in the messages, and durations in seconds turned into step counts as Python's round does.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <string>

#include "dlsm/errors.hpp"
#include "dlsm/model.hpp"
#include "parameters_for_tests.hpp"

using namespace dlsm;

namespace {

const Lattice& small_lattice() {
  static const Lattice L = hexagonal_lattice(0.01, 0.01, 0.001, 0.004);
  return L;
}

/// The message of the InvalidParameter that building a model from p throws ("" if none).
std::string refusal(const ModelParameters& p) {
  try {
    Model(small_lattice(), p, Restraints{}, {});
  } catch (const InvalidParameter& e) {
    return e.what();
  }
  return "";
}

ModelParameters drying() {
  auto p = testing_::elastic(100.0, 0.0, 1000.0);
  p.water_bonds = true;
  p.spring_failure = true;
  p.air_entry_strain = 0.02;
  p.weak_factor = 0.5;
  p.failure_strain = 0.002;
  p.failure_law = FailureLaw::brittle;
  p.drying.a = 0.05;
  p.drying.w0 = 0.3;
  p.drying.w_final = 0.2;
  return p;
}

}  // namespace

TEST(Parameters, EveryUnsetValueIsRefusedByName) {
  const std::pair<const char*, std::function<void(ModelParameters&)>> cases[] = {
      {"ModelParameters.k_n", [](ModelParameters& p) { p.k_n = kUnset; }},
      {"ModelParameters.k_s", [](ModelParameters& p) { p.k_s = kUnset; }},
      {"ModelParameters.density", [](ModelParameters& p) { p.density = kUnset; }},
      {"ModelParameters.damping", [](ModelParameters& p) { p.damping = kUnset; }},
      {"ModelParameters.dt ", [](ModelParameters& p) { p.dt = kUnset; }},
      {"ModelParameters.dt_safety", [](ModelParameters& p) { p.dt_safety = kUnset; }},
      {"ModelParameters.water_bonds", [](ModelParameters& p) { p.water_bonds.reset(); }},
      {"ModelParameters.spring_failure", [](ModelParameters& p) { p.spring_failure.reset(); }},
      {"ModelParameters.air_entry_strain", [](ModelParameters& p) { p.air_entry_strain = kUnset; }},
      {"ModelParameters.weak_factor", [](ModelParameters& p) { p.weak_factor = kUnset; }},
      {"ModelParameters.failure_strain", [](ModelParameters& p) { p.failure_strain = kUnset; }},
      {"ModelParameters.failure_law", [](ModelParameters& p) { p.failure_law.reset(); }},
      {"ModelParameters.softening_strain", [](ModelParameters& p) {
         p.failure_law = FailureLaw::softening; p.softening_strain = kUnset; }},
      {"ModelParameters.drying_duration and ModelParameters.drying_steps are both unset",
       [](ModelParameters& p) { p.drying_steps = kUnsetSteps; }},
      {"ModelParameters.relax_duration and ModelParameters.relax_steps are both unset",
       [](ModelParameters& p) { p.relax_steps = kUnsetSteps; }},
      {"ModelParameters.hold_duration", [](ModelParameters& p) { p.hold_duration = kUnset; }},
      {"DryingSchedule.a", [](ModelParameters& p) { p.drying.a = kUnset; }},
      {"DryingSchedule.w0", [](ModelParameters& p) { p.drying.w0 = kUnset; }},
      {"DryingSchedule.w_final", [](ModelParameters& p) { p.drying.w_final = kUnset; }},
  };
  ASSERT_EQ(refusal(drying()), "");
  for (const auto& [name, unset] : cases) {
    ModelParameters p = drying();
    unset(p);
    const std::string msg = refusal(p);
    EXPECT_NE(msg.find(name), std::string::npos) << name << ": " << msg;
    if (std::string(name).find(" are ") == std::string::npos)
      EXPECT_NE(msg.find("is not set"), std::string::npos) << msg;
  }
}

TEST(Parameters, LawsOffNeedNoneOfTheirValues) {
  // Without water bonds or spring failure, their thresholds and the drying law stay unset.
  EXPECT_EQ(refusal(testing_::elastic(100.0, 0.0, 1000.0)), "");
}

TEST(Parameters, MessagesNameTheEngineParameterValueAndRange) {
  auto p = testing_::elastic(-1.0, 0.0, 1000.0);
  EXPECT_EQ(refusal(p), "ModelParameters.k_n (normal stiffness, N/m) = -1 is invalid: allowed (0, inf)");
  p = testing_::elastic(100.0, 0.0, 1000.0);
  p.drying_duration = 1.0;  // and drying_steps = 1
  EXPECT_NE(refusal(p).find("are both set: set exactly one"), std::string::npos);
  p = drying();
  p.drying.tau = 3.0;  // differs from drying_steps x dt
  EXPECT_NE(refusal(p).find("ModelParameters.drying.tau"), std::string::npos);
}

TEST(Parameters, SofteningThatWouldSnapBackIsRefused) {
  auto p = drying();
  p.failure_law = FailureLaw::softening;
  p.softening_strain = 0.02;
  EXPECT_EQ(refusal(p), "");
  p.softening_strain = p.failure_strain;  // u_f = u*: a vertical drop
  const std::string msg = refusal(p);
  EXPECT_NE(msg.find("ModelParameters.softening_strain"), std::string::npos) << msg;
  EXPECT_NE(msg.find("snap back"), std::string::npos) << msg;
}

TEST(Parameters, StepsInRoundsHalfToEvenAsPython) {
  EXPECT_EQ(steps_in(2.5, 1.0), 2);
  EXPECT_EQ(steps_in(3.5, 1.0), 4);
  EXPECT_EQ(steps_in(0.5, 1.0), 0);
  EXPECT_EQ(steps_in(2.4999, 1.0), 2);
  EXPECT_EQ(steps_in(1e-3, 1e-6), 1000);
}

TEST(Parameters, DurationsInSecondsBecomeStepCounts) {
  ModelParameters p = drying();
  p.drying_steps = kUnsetSteps;
  p.relax_steps = kUnsetSteps;
  // An explicit dt, a power of two below the limit: the durations below divide exactly.
  const double limit = Model(small_lattice(), drying(), Restraints{}, {}).stable_dt();
  const double dt = std::ldexp(1.0, static_cast<int>(std::floor(std::log2(0.5 * limit))));
  p.dt = dt;
  p.drying_duration = 1000.4 * dt;
  p.relax_duration = 250.5 * dt;  // half: to even
  p.hold_duration = 0.2 * dt;     // under one step: still one
  const Model m(small_lattice(), p, Restraints{}, {});
  EXPECT_EQ(m.drying_steps(), 1000);
  EXPECT_EQ(m.relax_steps(), 250);
  EXPECT_EQ(m.hold_steps(), 1);
  EXPECT_EQ(m.parameters().drying.tau, p.drying_duration);  // tau stays the duration itself
  // Pseudo-time mode: tau = drying_steps x dt.
  const Model q(small_lattice(), drying(), Restraints{}, {});
  EXPECT_EQ(q.drying_steps(), 1);
  EXPECT_EQ(q.parameters().drying.tau, 1 * q.dt());
  EXPECT_EQ(q.hold_steps(), 0);
  // A model built from a model's parameters is the same model.
  const Model r(small_lattice(), m.parameters(), Restraints{}, {});
  EXPECT_EQ(r.dt(), m.dt());
  EXPECT_EQ(r.drying_steps(), m.drying_steps());
  EXPECT_EQ(r.parameters().drying.tau, m.parameters().drying.tau);
}
