// Burgers closed forms of chapter 3 checked against each other: the creep compliance (eq. 3.5) and
// the relaxation modulus (eq. 3.9) are inverse kernels (∫ E(t−s) dJ(s) = t), and the dynamic
// modulus and phase angle of eq. 3.16/3.13 agree with the complex compliance of eq. 3.10.

#include <gtest/gtest.h>

#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>

#include "hmadem/rheology/burgers_model.hpp"

namespace hmadem::rheology {
namespace {

// Table 3.1 of the founding document, Superpave mastic at 150 °C (MPa, MPa·s).
const BurgersParameters kSuperpave150{19.960, 1030.856, 19.255, 3.717};

// Rate of creep dJ/ds for s > 0 (derivative of eq. 3.5); J jumps by 1/E1 at s = 0.
double creepRate(const BurgersParameters& p, double s) {
  return 1.0 / p.maxwellViscosity +
         std::exp(-p.kelvinStiffness * s / p.kelvinViscosity) / p.kelvinViscosity;
}

TEST(BurgersModel, RelaxationAndCreepConvolveToTime) {
  // Creep and relaxation are inverse kernels: s·Ê(s) · s·Ĵ(s) = 1 in Laplace space, so
  // ∫0^t E(t−s) J(s) ds = t. Checked at times spanning both retardation (0.193 s) and relaxation
  // (51.6 s) times of the Superpave parameters.
  // Tolerance 1e-8 relative: adaptive Gauss–Kronrod at 1e-12, well-conditioned integrand.
  for (double t : {0.01, 0.1, 0.193, 1.0, 10.0, 51.6, 500.0}) {
    const auto integrand = [&](double s) {
      return relaxationModulus(kSuperpave150, t - s) * creepCompliance(kSuperpave150, s);
    };
    const double integral =
        boost::math::quadrature::gauss_kronrod<double, 61>::integrate(integrand, 0.0, t, 15, 1e-12);
    EXPECT_NEAR(integral / t, 1.0, 1e-8) << "t = " << t << " s";
  }
}

TEST(BurgersModel, StieltjesConvolutionIsUnitStep) {
  // The Stieltjes form of the same identity: ∫0^t E(t−s) dJ(s) = E(t)/E1 + ∫0^t E(t−s) J'(s) ds = 1
  // for every t > 0 (a unit step of stress). Tolerance 1e-8.
  for (double t : {0.01, 0.2, 2.0, 50.0, 300.0}) {
    const auto integrand = [&](double s) {
      return relaxationModulus(kSuperpave150, t - s) * creepRate(kSuperpave150, s);
    };
    const double integral =
        boost::math::quadrature::gauss_kronrod<double, 61>::integrate(integrand, 0.0, t, 15, 1e-12);
    const double jump = relaxationModulus(kSuperpave150, t) / kSuperpave150.maxwellStiffness;
    EXPECT_NEAR(jump + integral, 1.0, 1e-8) << "t = " << t << " s";
  }
}

TEST(BurgersModel, ShortAndLongTimeLimits) {
  // E(0) = E1 (the Maxwell spring alone), J(0) = 1/E1; J grows as t/η1 at long times.
  EXPECT_NEAR(relaxationModulus(kSuperpave150, 0.0), kSuperpave150.maxwellStiffness, 1e-9);
  EXPECT_NEAR(creepCompliance(kSuperpave150, 0.0), 1.0 / kSuperpave150.maxwellStiffness, 1e-12);
  const double t = 1e4;  // ≫ η2/E2: the Kelvin element has fully retarded
  EXPECT_NEAR(creepCompliance(kSuperpave150, t),
              1.0 / kSuperpave150.maxwellStiffness + t / kSuperpave150.maxwellViscosity +
                  1.0 / kSuperpave150.kelvinStiffness,
              1e-12);
}

TEST(BurgersModel, DynamicModulusMatchesComplexCompliance) {
  // |E*| = 1/|D*| (eq. 3.15) and δ = −arg D* (eq. 3.11, 3.13), to round-off (1e-12 relative).
  for (double omega : {1e-3, 0.1, 1.0, 6.28, 100.0, 1e4}) {
    const std::complex<double> d = complexCompliance(kSuperpave150, omega);
    EXPECT_NEAR(dynamicModulus(kSuperpave150, omega) * std::abs(d), 1.0, 1e-12);
    EXPECT_NEAR(phaseAngle(kSuperpave150, omega), -std::arg(d), 1e-12);
  }
  // Glassy limit: at ω → ∞ only the Maxwell spring responds (|E*| → E1, δ → 0); 0.1 %.
  EXPECT_NEAR(dynamicModulus(kSuperpave150, 1e7) / kSuperpave150.maxwellStiffness, 1.0, 1e-3);
  // Flow limit: at ω → 0 the Maxwell dashpot dominates (|E*| → ω η1, δ → 90°); 0.1 %.
  const double omega = 1e-6;
  EXPECT_NEAR(dynamicModulus(kSuperpave150, omega) / (omega * kSuperpave150.maxwellViscosity), 1.0,
              1e-3);
}

}  // namespace
}  // namespace hmadem::rheology
