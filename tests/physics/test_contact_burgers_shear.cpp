// Shear direction of the Burgers law: creep under a constant tangential force at a constant normal
// force (eq. 3.5 with the shear parameters, continuum values × D / (2 + 2ν), appendix A2), the
// Coulomb cap with a consistent Kelvin state while sliding, and the shear state carried with a
// rotating contact frame. The law is driven alone.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "burgers_drive.hpp"
#include "hmadem/rheology/burgers_model.hpp"

namespace hmadem {
namespace {

constexpr double kSumRadii = 2.36e-3;        // two 2.36 mm aggregates
const BurgersLawParameters kSuperpave150{};  // defaults: table 3.1 Superpave 150 °C, ν = 0.35

TEST(BurgersShear, ShearParametersAreNormalOnesOver2Plus2Nu) {
  const BurgersLaw law(kSuperpave150);
  const BurgersElement n = law.normalElement(kSumRadii), s = law.shearElement(kSumRadii);
  // Appendix A2: K = E·D, C = η·D; shear divided by 2 + 2ν. E in MPa → Pa.
  EXPECT_NEAR(n.maxwellStiffness, 19.960e6 * kSumRadii, 1e-9 * n.maxwellStiffness);
  EXPECT_NEAR(n.kelvinViscosity, 3.717e6 * kSumRadii, 1e-9 * n.kelvinViscosity);
  EXPECT_NEAR(s.maxwellStiffness, n.maxwellStiffness / 2.7, 1e-9 * s.maxwellStiffness);
  EXPECT_NEAR(s.maxwellViscosity, n.maxwellViscosity / 2.7, 1e-9 * s.maxwellViscosity);
  EXPECT_NEAR(s.kelvinStiffness, n.kelvinStiffness / 2.7, 1e-9 * s.kelvinStiffness);
  EXPECT_NEAR(s.kelvinViscosity, n.kelvinViscosity / 2.7, 1e-9 * s.kelvinViscosity);
}

TEST(BurgersShear, CreepUnderConstantNormalForceFollowsEq35) {
  const BurgersLaw law(kSuperpave150);
  const BurgersElement shear = law.shearElement(kSumRadii);
  const double dt = 1e-3, normal = 2.0, tangential = 0.4;  // N; 0.4 < tan φ · 2 = 1: no sliding
  test::BurgersDrive drive(law, dt, kSumRadii);
  drive.stepToNormalForce(normal);  // the contact forms at t = 0 with no shear
  // The tangential force jumps from 0 (step 0) to its value (step 1). The centered scheme sees
  // a jump between two samples as a ramp over that step, i.e. a step at its midpoint: creep time
  // counts from t = dt/2. (Counting from t = 0 or dt shifts the curve by half a step: an error
  // of K_m,s·Δt/(2 C_k,s) ≈ 0.3 % at the start here.)
  double worst = 0.0;
  for (int n = 1; n <= 20000; ++n) {  // 20 s: 100 Kelvin times and part of the viscous tail
    const double t = (static_cast<double>(n) - 0.5) * dt;
    const double slip = drive.stepToShearForce(tangential, normal);
    ASSERT_NEAR(drive.history.normalForce, normal, 1e-9 * normal);
    ASSERT_NEAR(-drive.history.shearForce.dot(test::kTangent), tangential, 1e-9 * tangential);
    ASSERT_EQ(drive.history.flags & BurgersLaw::kSliding, 0u);
    const double analytic = tangential * rheology::creepCompliance(shear, t);
    worst = std::max(worst, std::abs(slip - analytic) / analytic);
  }
  EXPECT_LT(worst, 0.005);  // issue 3: within 0.5 % of eq. 3.5
  EXPECT_LT(worst, 1e-4);   // second order at Δt = τ_k/190 once the step is placed right
}

TEST(BurgersShear, FrictionCapHoldsAndSlidingKelvinStateIsThatOfTheCappedForce) {
  BurgersLawParameters p = kSuperpave150;
  p.friction_angle_deg = 30.0;
  const BurgersLaw law(p);
  const BurgersElement shear = law.shearElement(kSumRadii);
  const double mu = std::tan(30.0 * kPi / 180.0);
  const double dt = 1e-4, normal = 1.0, speed = 1e-3;  // m/s of tangential sliding
  const double cap = mu * normal;
  test::BurgersDrive run(law, dt, kSumRadii);
  run.stepToNormalForce(normal);
  double slideStart = -1.0, kelvinAtStart = 0.0;
  for (int n = 1; n <= 40000; ++n) {  // 4 s, most of it sliding
    const double t = static_cast<double>(n) * dt;
    // Normal force held at `normal` by the overlap; tangential displacement grows at `speed`.
    run.stepToNormalForce(normal, speed * dt);
    const ContactForce f{run.history.normalForce, run.history.shearForce};
    const double magnitude = f.tangential.norm();
    ASSERT_LE(magnitude, cap * (1.0 + 1e-12));  // Coulomb: |f_s| ≤ tan φ · f_n
    ASSERT_NEAR(f.tangential.dot(test::kNormal), 0.0, 1e-12 * cap);
    const bool sliding = (run.history.flags & BurgersLaw::kSliding) != 0;
    if (sliding && slideStart < 0.0) {
      slideStart = t;
      kelvinAtStart = run.history.shearKelvin.dot(test::kTangent);
    }
    if (slideStart >= 0.0) {
      ASSERT_TRUE(sliding) << t;  // once sliding at a constant rate, it keeps sliding
      ASSERT_NEAR(magnitude, cap, 1e-12 * cap);
      ASSERT_LT(f.tangential.dot(test::kTangent), 0.0);  // opposes the motion of i
    }
  }
  ASSERT_GT(slideStart, 0.0);
  ASSERT_LT(slideStart, 1.0);  // slides within the first second at this rate
  // While sliding, the Kelvin element carries the capped force (a slider in series): its
  // displacement follows the Kelvin creep under `cap` from its value at the onset.
  const double tau = shear.kelvinViscosity / shear.kelvinStiffness;
  const double elapsed = 4.0 - slideStart;
  const double expected = cap / shear.kelvinStiffness +
                          (kelvinAtStart - cap / shear.kelvinStiffness) * std::exp(-elapsed / tau);
  // 1e-9: the trapezoidal Kelvin update converges exactly to cap/K_k. Advancing u_k with the
  // uncapped force, as appendix A2 does, is off by 0.15 % here (measured).
  EXPECT_NEAR(run.history.shearKelvin.dot(test::kTangent), expected, 1e-9 * expected);

  // Reversing the motion unloads elastically at once: no excess force was stored.
  run.geometry.relativeVelocity = -test::kTangent * speed;
  const ContactForce back = law.force(run.geometry, run.history, dt);
  EXPECT_LT(back.tangential.norm(), cap);
  EXPECT_EQ(run.history.flags & BurgersLaw::kSliding, 0u);
}

TEST(BurgersShear, ShearStateRotatesWithTheContactFrame) {
  const BurgersLaw law(kSuperpave150);
  const double dt = 1e-5, normal = 1.0;
  test::BurgersDrive drive(law, dt, kSumRadii);
  drive.stepToNormalForce(normal);
  for (int n = 0; n < 100; ++n) drive.stepToShearForce(0.2, normal);
  const double before = drive.history.shearForce.norm();
  // Turn the normal by 90° about y in 1000 steps (10 ms ≪ relaxation times), no tangential
  // displacement: the shear force must stay in the tangent plane and keep (almost) its size.
  ContactGeometry g = drive.geometry;
  g.relativeVelocity.setZero();
  for (int n = 1; n <= 1000; ++n) {
    const double a = 0.5 * kPi * n / 1000.0;
    g.normal = Vec3(std::sin(a), 0.0, std::cos(a));
    const ContactForce f = law.force(g, drive.history, dt);
    ASSERT_NEAR(f.tangential.dot(g.normal), 0.0, 1e-12 * before);
  }
  // Carried from +x (force −x on i) to −z: the frame turned, the force turned with it.
  EXPECT_GT(-drive.history.shearForce.dot(Vec3(0.0, 0.0, -1.0)), 0.9 * before);
  // At constant overlap the element relaxes a little over 10 ms (Kelvin time 0.19 s).
  EXPECT_GT(drive.history.shearForce.norm(), 0.9 * before);
}

}  // namespace
}  // namespace hmadem
