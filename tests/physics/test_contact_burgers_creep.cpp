// Creep and dynamic (sinusoidal) response of one Burgers contact under a prescribed normal force,
// against the closed forms of chapter 3: creep compliance (eq. 3.5) and the dynamic modulus and
// phase angle (eq. 3.10–3.16) in contact form. The law is driven alone.

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "burgers_drive.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/rheology/burgers_model.hpp"

namespace hmadem {
namespace {

// Superpave mastic at 150 °C (table 3.1) between two 2.36 mm aggregates: D = R_a + R_b = 2.36 mm.
constexpr double kSumRadii = 2.36e-3;
BurgersLaw superpave150() {
  BurgersLawParameters p;  // the defaults are table 3.1, Superpave, 150 °C
  p.E1_MPa = 19.960;
  p.eta1_MPa_s = 1030.856;
  p.E2_MPa = 19.255;
  p.eta2_MPa_s = 3.717;
  return BurgersLaw(p);
}

// Largest relative error of the simulated creep overlap against F·D(t) (eq. 3.5) on [0, T].
double creepError(const BurgersLaw& law, double force, double dt, double duration) {
  const rheology::BurgersParameters e = law.normalElement(kSumRadii);
  test::BurgersDrive drive(law, dt, kSumRadii);
  double worst = 0.0;
  const auto steps = static_cast<long>(std::lround(duration / dt));
  for (long n = 0; n <= steps; ++n) {
    const double t = static_cast<double>(n) * dt;
    const double simulated = drive.stepToNormalForce(force);
    EXPECT_NEAR(drive.history.normalForce, force, 1e-9 * force);  // the control holds
    const double analytic = force * rheology::creepCompliance(e, t);
    worst = std::max(worst, std::abs(simulated - analytic) / analytic);
  }
  return worst;
}

TEST(BurgersCreep, Superpave150FollowsEq35) {
  // 5 Kelvin retardation times (η2/E2 = 0.19 s) and a long viscous tail: 100 s.
  const double err = creepError(superpave150(), 1.0, 1e-3, 100.0);
  EXPECT_LT(err, 0.005);  // issue 3: within 0.5 % of eq. 3.5
  EXPECT_LT(err, 1e-5);   // second-order scheme at Δt = 1e-3 s ≈ τ_k/200
}

TEST(BurgersCreep, DocumentCaseFollowsEq35) {
  BurgersLawParameters p;
  p.scaleWithRadii = false;  // K_k = K_m = 1.2e8, C_k = C_m = 3e8 (fig. 2.7)
  EXPECT_LT(creepError(BurgersLaw(p), 1e3, 1e-3, 30.0), 0.005);
}

TEST(BurgersCreep, SecondOrderInTimeStep) {
  BurgersLawParameters p;
  p.scaleWithRadii = false;
  const BurgersLaw law(p);
  const double e1 = creepError(law, 1e3, 0.2, 20.0);
  const double e2 = creepError(law, 1e3, 0.1, 20.0);
  EXPECT_NEAR(e1 / e2, 4.0, 0.3);  // ratio 4 ± 0.3: second order
}

// Sinusoidal force about a static preload, steady state, creep drift removed: the overlap
// amplitude gives |E*| = amplitude_F / amplitude_u and its lag the phase angle.
struct DynamicResult {
  double modulus;
  double phase;
};
DynamicResult sinusoid(const BurgersLaw& law, double frequency, double amplitude) {
  const double omega = 2.0 * kPi * frequency;
  const double period = 1.0 / frequency;
  const double dt = period / 2000.0;  // phase error of the scheme ≈ (ωΔt)²/12 ≈ 1e-6
  const double tauKelvin =
      law.normalElement(kSumRadii).kelvinViscosity / law.normalElement(kSumRadii).kelvinStiffness;
  // Transients decay with the Kelvin time only (force control): skip 20 τ_k and ≥ 2 periods,
  // then read 3 whole periods.
  const double start = std::max(2.0 * period, period * std::ceil(20.0 * tauKelvin / period));
  const double end = start + 3.0 * period;
  test::BurgersDrive drive(law, dt, kSumRadii);
  const double preload = 2.0 * amplitude;  // keeps the contact closed
  std::vector<double> t, u;
  const auto steps = static_cast<long>(std::lround(end / dt));
  for (long n = 0; n <= steps; ++n) {
    const double time = static_cast<double>(n) * dt;
    const double overlap = drive.stepToNormalForce(preload + amplitude * std::sin(omega * time));
    if (time >= start) {
      t.push_back(time);
      u.push_back(overlap);
    }
  }
  const test::SineFit fit = test::fitSine(t, u, omega);
  return {amplitude / fit.amplitude, fit.lag};
}

TEST(BurgersDynamic, Superpave150MatchesEq316From001To25Hz) {
  const BurgersLaw law = superpave150();
  const rheology::BurgersParameters e = law.normalElement(kSumRadii);
  // The frequencies of the document's dynamic modulus tests (ch. 3).
  for (const double f : {0.01, 0.1, 0.2, 0.5, 1.0, 2.5, 10.0, 20.0, 25.0}) {
    const DynamicResult r = sinusoid(law, f, 0.1);
    const double omega = 2.0 * kPi * f;
    SCOPED_TRACE(f);
    // issue 3: within 1 % of |E*| and 0.5° of phase.
    EXPECT_NEAR(r.modulus / rheology::dynamicModulus(e, omega), 1.0, 0.01);
    EXPECT_NEAR(r.phase / units::deg, rheology::phaseAngle(e, omega) / units::deg, 0.5);
  }
}

}  // namespace
}  // namespace hmadem
