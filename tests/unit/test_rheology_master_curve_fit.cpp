// The joint master-curve fit (eq. 3.23 with eq. 3.22 shifts) recovers a known sigmoid and known
// shift coefficients from synthetic data in the document's test plan (5, 20, 30 °C at its nine
// frequencies) with 2 % multiplicative noise, seeded. "Recovered" means within 3 standard errors
// (from the Ceres covariance), and the standard errors are checked to be honest over many noise
// draws.

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hmadem/core/error.hpp"
#include "hmadem/rheology/master_curve_fit.hpp"

namespace hmadem::rheology {
namespace {

const double kTestFrequencies_Hz[] = {0.01, 0.1, 0.2, 0.5, 1.0, 2.5, 10.0, 20.0, 25.0};
const double kTestTemperatures_C[] = {5.0, 20.0, 30.0};
// A mastic-like sigmoid at 20 °C: |E*| from 10^0.5 ≈ 3 MPa to 10^3.5 ≈ 3 GPa, inflection near
// 0.03 Hz. The shift coefficients are typical of asphalt binders near room temperature.
const SigmoidMasterCurve kSigmoid{0.5, 3.0, -0.8, -0.55};
const ShiftFunction kWlf{ShiftForm::Wlf, 20.0, {15.0, 130.0}};
const ShiftFunction kArrhenius{ShiftForm::Arrhenius, 20.0, {180.0}};  // kJ/mol

DynamicModulusData synthetic(const MasterCurve& truth, unsigned seed, double noise = 0.02) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> normal(0.0, 1.0);
  DynamicModulusData data;
  data.source = "synthetic";
  int line = 2;
  for (double t : kTestTemperatures_C) {
    for (double f : kTestFrequencies_Hz) {
      const double modulus = std::pow(10.0, truth.log10Modulus_MPa(f, t));
      data.points.push_back({t, f, modulus * (1.0 + noise * normal(rng)), std::nullopt, line++});
    }
  }
  return data;
}

std::vector<double> parameters(const MasterCurve& c) {
  std::vector<double> v = {c.sigmoid.delta, c.sigmoid.alpha, c.sigmoid.beta, c.sigmoid.gamma};
  v.insert(v.end(), c.shift.coefficients.begin(), c.shift.coefficients.end());
  return v;
}

std::vector<double> standardErrors(const MasterCurveFit& fit) {
  std::vector<double> v(fit.sigmoidStandardErrors, fit.sigmoidStandardErrors + 4);
  v.insert(v.end(), fit.shiftStandardErrors.begin(), fit.shiftStandardErrors.end());
  return v;
}

void expectRecovered(const ShiftFunction& shift) {
  const MasterCurve truth{kSigmoid, shift};
  const MasterCurveFit fit = fitMasterCurve(synthetic(truth, 20111), {shift.form, 20.0});
  ASSERT_TRUE(fit.statistics.covarianceAvailable);
  const auto want = parameters(truth), got = parameters(fit.curve), se = standardErrors(fit);
  ASSERT_EQ(got.size(), want.size());
  for (std::size_t k = 0; k < want.size(); ++k) {
    EXPECT_TRUE(std::isfinite(se[k]) && se[k] > 0.0) << k;
    EXPECT_NEAR(got[k], want[k], 3.0 * se[k]) << shiftFormName(shift.form) << " parameter " << k;
  }
  // 2 % noise on |E*| is 0.0087 in log10: the residual spread must say so (±30 % for 27 points).
  EXPECT_NEAR(fit.statistics.residualStdDev, 0.02 / std::log(10.0), 0.3 * 0.0087);
  EXPECT_GT(fit.statistics.rSquared, 0.999);
}

TEST(MasterCurveFit, RecoversWlfSigmoidWithinThreeSigma) {
  expectRecovered(kWlf);
}

TEST(MasterCurveFit, RecoversArrheniusSigmoidWithinThreeSigma) {
  expectRecovered(kArrhenius);
}

TEST(MasterCurveFit, ExactDataGivesExactParameters) {
  // No noise: every parameter to 1e-6 (solver tolerance), for each shift form.
  for (const ShiftFunction& shift :
       {kWlf, kArrhenius, ShiftFunction{ShiftForm::Polynomial, 20.0, {-0.12, 6e-4}}}) {
    const MasterCurve truth{kSigmoid, shift};
    const MasterCurveFit fit = fitMasterCurve(synthetic(truth, 1, 0.0), {shift.form, 20.0});
    const auto want = parameters(truth), got = parameters(fit.curve);
    for (std::size_t k = 0; k < want.size(); ++k) {
      EXPECT_NEAR(got[k], want[k], 1e-6 * std::max(1.0, std::abs(want[k])))
          << shiftFormName(shift.form) << " parameter " << k;
    }
  }
}

TEST(MasterCurveFit, StandardErrorsAreHonestOverNoiseDraws) {
  // A standard error makes a claim: over 200 seeded noise draws (Arrhenius, 5 parameters), the
  // true delta and the true activation energy lie within 2 standard errors in about 95 % of the
  // draws. Accepted: 88–99 % (binomial 95 % ± 3.5 σ for n = 200, plus the linearisation).
  const MasterCurve truth{kSigmoid, kArrhenius};
  int insideDelta = 0, insideEa = 0;
  const int draws = 200;
  for (int i = 0; i < draws; ++i) {
    const MasterCurveFit fit = fitMasterCurve(synthetic(truth, 1000u + static_cast<unsigned>(i)),
                                              {ShiftForm::Arrhenius, 20.0});
    insideDelta +=
        std::abs(fit.curve.sigmoid.delta - kSigmoid.delta) < 2.0 * fit.sigmoidStandardErrors[0];
    insideEa +=
        std::abs(fit.curve.shift.coefficients[0] - 180.0) < 2.0 * fit.shiftStandardErrors[0];
  }
  EXPECT_GE(insideDelta, 176);
  EXPECT_LE(insideDelta, 198);
  EXPECT_GE(insideEa, 176);
  EXPECT_LE(insideEa, 198);
}

TEST(MasterCurveFit, BadInputIsRejected) {
  const MasterCurve truth{kSigmoid, kWlf};
  DynamicModulusData data = synthetic(truth, 3);
  // A shift with a single temperature.
  DynamicModulusData single = data;
  single.points.resize(9);
  EXPECT_THROW(fitMasterCurve(single, {ShiftForm::Wlf, 20.0}), InputError);
  // Fewer points than parameters + 1 (6 parameters for WLF).
  DynamicModulusData few = data;
  few.points = {data.points[0],  data.points[1],  data.points[9],
                data.points[10], data.points[18], data.points[19]};
  EXPECT_THROW(fitMasterCurve(few, {ShiftForm::Wlf, 20.0}), InputError);
  // A non-positive modulus, named with its line.
  DynamicModulusData bad = data;
  bad.points[4].modulus_MPa = 0.0;
  try {
    fitMasterCurve(bad, {ShiftForm::Wlf, 20.0});
    ADD_FAILURE() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.context().key, "dynamic_modulus_MPa");
    EXPECT_EQ(e.context().line, 6);
  }
}

}  // namespace
}  // namespace hmadem::rheology
