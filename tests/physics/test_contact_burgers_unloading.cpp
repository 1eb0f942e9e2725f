// Loading–unloading of one Burgers contact and the no-tension policy. The signed change of
// overlap (eq. 2.36–2.37) makes the force fall while the overlap shrinks; appendix A2's |n·v|
// would push harder instead. Once the element would pull, the law applies zero force and the
// Kelvin element recovers freely; when the overlap stops shrinking, the delayed elastic recovery
// pushes again, exactly as a Burgers element started from the carried state. The law is driven
// alone with a prescribed overlap history.

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "burgers_drive.hpp"
#include "hmadem/rheology/burgers_model.hpp"

namespace hmadem {
namespace {

constexpr double kSumRadii = 2.36e-3;  // Superpave 150 °C (table 3.1) between 2.36 mm aggregates

// Force under the overlap ramp u = v·t from t = 0 (Boltzmann superposition of eq. 2.41):
// f = v ∫0^t E(τ) dτ with E the relaxation modulus of burgers_model.hpp.
double rampForce(const rheology::BurgersParameters& p, double speed, double t) {
  if (t <= 0.0) return 0.0;
  const rheology::BurgersOperator op = rheology::burgersOperator(p);
  const double root = std::sqrt(op.p1 * op.p1 - 4.0 * op.p2);
  const double r1 = (op.p1 - root) / (2.0 * op.p2), r2 = (op.p1 + root) / (2.0 * op.p2);
  const double integral = ((op.q1 - op.q2 * r1) * (1.0 - std::exp(-r1 * t)) / r1 -
                           (op.q1 - op.q2 * r2) * (1.0 - std::exp(-r2 * t)) / r2) /
                          root;
  return speed * integral;
}

TEST(BurgersUnloading, ForceFallsWhileOverlapShrinksThenNoTensionThenRecovery) {
  const BurgersLaw law{BurgersLawParameters{}};
  const BurgersElement e = law.normalElement(kSumRadii);
  const double dt = 1e-4, speed = 1e-5, ramp = 1.0;  // 10 µm in 1 s, then back
  test::BurgersDrive drive(law, dt, kSumRadii);
  const auto rampSteps = static_cast<int>(std::lround(ramp / dt));

  // Loading, then unloading at the same rate while the element still pushes.
  double peak = 0.0, worst = 0.0, previous = 0.0;
  int n = 1, cutStep = -1;
  for (; n <= 2 * rampSteps - 1000; ++n) {  // stop 0.1 s before the overlap would vanish
    const double t = n * dt;
    const double overlap = speed * (t <= ramp ? t : 2.0 * ramp - t);
    const double f = drive.step(overlap).normal;
    const bool cut = (drive.history.flags & BurgersLaw::kTensionCut) != 0;
    if (cut) {
      cutStep = n;
      break;
    }
    const double analytic = rampForce(e, speed, t) - 2.0 * rampForce(e, speed, t - ramp);
    peak = std::max(peak, f);
    worst = std::max(worst, std::abs(f - analytic));
    if (t > ramp + dt) {
      ASSERT_LT(f, previous) << t;  // falls while the overlap shrinks
    }
    previous = f;
  }
  EXPECT_LT(worst / peak, 0.005);          // within 0.5 % of the peak force of the closed form
  ASSERT_GT(cutStep, rampSteps);           // the element stops pushing before the overlap is gone:
  ASSERT_GT(drive.geometry.overlap, 0.0);  // viscous and delayed deformation remain

  // No tension: zero force, and the Kelvin element recovers freely, u_k ∝ exp(−K_k t/C_k).
  const double kelvinAtCut = drive.history.normalKelvin;
  ASSERT_GT(kelvinAtCut, 0.0);
  const int holdStep = 2 * rampSteps - 1000;
  for (++n; n <= holdStep; ++n) {
    const double t = n * dt;
    const double f = drive.step(speed * (2.0 * ramp - t)).normal;
    ASSERT_EQ(f, 0.0) << t;
    ASSERT_EQ(drive.history.normalForce, 0.0);
    ASSERT_NE(drive.history.flags & BurgersLaw::kTensionCut, 0u) << t;
  }
  const double freeTime = (holdStep - cutStep) * dt;
  const double kelvinFree =
      kelvinAtCut * std::exp(-e.kelvinStiffness / e.kelvinViscosity * freeTime);
  EXPECT_NEAR(drive.history.normalKelvin, kelvinFree,
              1e-4 * kelvinFree);  // trapezoidal, τ_k/Δt ≈ 2000

  // Overlap held from here: delayed elastic recovery of the Kelvin element pushes again. The
  // closed form is the Burgers element at fixed u from (f, u_k) = (0, u_k0):
  //   C_k u̇_k = f − K_k u_k,   ḟ = −K_m (u̇_k + f/C_m).
  Eigen::Matrix2d m;
  m << -e.maxwellStiffness / e.kelvinViscosity - e.maxwellStiffness / e.maxwellViscosity,
      e.maxwellStiffness * e.kelvinStiffness / e.kelvinViscosity, 1.0 / e.kelvinViscosity,
      -e.kelvinStiffness / e.kelvinViscosity;
  const Eigen::EigenSolver<Eigen::Matrix2d> eig(m);
  const Eigen::Matrix2cd v = eig.eigenvectors();
  const Eigen::Vector2cd c = v.inverse() * Eigen::Vector2cd(0.0, drive.history.normalKelvin);
  const double hold = drive.geometry.overlap;
  double recoveryPeak = 0.0, recoveryWorst = 0.0;
  for (int k = 1; k <= 20000; ++k) {  // 2 s ≈ 10 Kelvin times
    const double t = k * dt;
    const double f = drive.step(hold).normal;
    const Eigen::Vector2cd x = v * (c.array() * (eig.eigenvalues().array() * t).exp()).matrix();
    ASSERT_GE(f, 0.0);
    recoveryPeak = std::max(recoveryPeak, f);
    recoveryWorst = std::max(recoveryWorst, std::abs(f - x(0).real()));
  }
  EXPECT_GT(recoveryPeak, 0.05 * peak);            // the recovery is a real push, not rounding
  EXPECT_LT(recoveryWorst / recoveryPeak, 0.005);  // within 0.5 % of the closed form
}

TEST(BurgersUnloading, WithTensionAllowedTheForceTurnsNegative) {
  BurgersLawParameters p;
  p.allowTension = true;
  const BurgersLaw law(p);
  const BurgersElement e = law.normalElement(kSumRadii);
  const double dt = 1e-4, speed = 1e-5, ramp = 1.0;
  test::BurgersDrive drive(law, dt, kSumRadii);
  double worst = 0.0, peak = 0.0, last = 0.0;
  for (int n = 1; n < 2 * static_cast<int>(std::lround(ramp / dt)) - 100; ++n) {
    const double t = n * dt;
    last = drive.step(speed * (t <= ramp ? t : 2.0 * ramp - t)).normal;
    peak = std::max(peak, last);
    const double analytic = rampForce(e, speed, t) - 2.0 * rampForce(e, speed, t - ramp);
    worst = std::max(worst, std::abs(last - analytic));
  }
  EXPECT_LT(last, 0.0);  // pulled near the end of the unloading: an adhesive mastic bridge
  EXPECT_LT(worst / peak, 0.005);  // the linear closed form holds through the sign change
}

TEST(BurgersUnloading, SeparationResetsTheContact) {
  const BurgersLaw law{BurgersLawParameters{}};
  test::BurgersDrive drive(law, 1e-4, kSumRadii);
  drive.step(1e-5);
  drive.step(1.1e-5);
  EXPECT_EQ(drive.step(-1e-7).normal, 0.0);
  EXPECT_EQ(drive.history.active, 0u);  // the next touch is a new contact (eq. 2.38–2.40)
  const double f = drive.step(2e-6).normal;
  EXPECT_NEAR(f, law.normalElement(kSumRadii).maxwellStiffness * 2e-6, 1e-12 * f);
}

}  // namespace
}  // namespace hmadem
