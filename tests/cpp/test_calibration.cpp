// Calibration (paper eqs 1-3) and the drying schedule (eqs 5, 6, 14).
#include <gtest/gtest.h>

#include <cmath>

#include "dlsm/calibration.hpp"
#include "dlsm/drying_schedule.hpp"
#include "dlsm/errors.hpp"

using namespace dlsm;

TEST(Calibration, ThreeDMatchesEquations1And2) {
  const double E = 1e5, nu = 0.2, a = 1500.0;
  const auto k = calibrate(E, nu, a, Formulation::ThreeD);
  EXPECT_DOUBLE_EQ(k.k_n, 3 * E / (a * (1 - 2 * nu)));
  EXPECT_DOUBLE_EQ(k.k_s, 3 * E * (1 - 4 * nu) / (a * (1 + nu) * (1 - 2 * nu)));
}

TEST(Calibration, ShearVanishesAtTheLimitAndIsRefusedAbove) {
  EXPECT_EQ(calibrate(1e5, 0.25, 10.0, Formulation::ThreeD).k_s, 0.0);
  EXPECT_EQ(calibrate(1e5, 0.25, 10.0, Formulation::PlaneStrain).k_s, 0.0);
  EXPECT_THROW(calibrate(1e5, 0.3, 10.0, Formulation::ThreeD), InvalidParameter);
  EXPECT_NO_THROW(calibrate(1e5, 0.3, 10.0, Formulation::PlaneStress));
  EXPECT_THROW(calibrate(1e5, 0.34, 10.0, Formulation::PlaneStress), InvalidParameter);
  EXPECT_THROW(calibrate(-1.0, 0.2, 10.0, Formulation::ThreeD), InvalidParameter);
  EXPECT_THROW(calibrate(1e5, 0.2, 0.0, Formulation::ThreeD), InvalidParameter);
}

TEST(Calibration, ErrorNamesParameterValueAndRange) {
  try {
    calibrate(1e5, 0.4, 10.0, Formulation::ThreeD);
    FAIL();
  } catch (const InvalidParameter& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("nu"), std::string::npos);
    EXPECT_NE(m.find("0.4"), std::string::npos);
    EXPECT_NE(m.find("1/4"), std::string::npos);
  }
}

TEST(Drying, ExponentFromEquation14) {
  // eps_v^f = 0.145 at w_f = 22 %: a = -ln(1 - 0.145/3) = 0.04954; the paper prints 0.0483.
  const double a = exponent_from_volumetric_strain(0.145);
  EXPECT_NEAR(a, 0.049541, 1e-6);
  // Eq 14 read back: the linear shrinkage 1 - exp(-a) is eps_v^f / 3 (the 0.0483 the paper
  // prints is that linear strain, not the exponent, which is 2.6 % larger).
  EXPECT_NEAR(-std::expm1(-a), 0.145 / 3.0, 1e-15);
  EXPECT_GT(a / (0.145 / 3.0) - 1.0, 0.02);
}

TEST(Drying, SchedulesReachTheFinalStrainAndWaterContent) {
  DryingSchedule s;
  s.law = DryingLaw::Exponential;
  s.a = exponent_from_volumetric_strain(0.145);
  s.tau = 2.0;
  s.w0 = 0.319;
  s.w_final = 0.22;
  EXPECT_NEAR(s.shrinkage_strain(2.0), 0.145 / 3.0, 1e-15);
  EXPECT_EQ(s.shrinkage_strain(0.0), 0.0);
  EXPECT_NEAR(s.shrinkage_strain(5.0), 0.145 / 3.0, 1e-15);  // held after tau
  EXPECT_NEAR(s.water_content(1.0), 0.5 * (0.319 + 0.22), 1e-15);
  s.law = DryingLaw::Linear;
  s.eps_v_final = 0.145;
  EXPECT_NEAR(s.shrinkage_strain(1.0), 0.145 / 6.0, 1e-15);
}
