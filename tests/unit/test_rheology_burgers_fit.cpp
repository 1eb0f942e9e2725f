// Burgers parameters recovered by the fitter of section 3.5 (eq. 3.16, 3.13), from curves of
// known parameters.

#include <gtest/gtest.h>

#include <cmath>

#include "hmadem/rheology/burgers_fit.hpp"
#include "hmadem/rheology/master_curve_fit.hpp"

namespace hmadem::rheology {
namespace {

// Table 3.1 / 4.2 of the founding document, Superpave mastic (MPa, MPa·s).
struct TableRow {
  double temperature_C;
  BurgersParameters parameters;
};
const TableRow kSuperpave[] = {{110.0, {53.227, 1085.284, 24.711, 5.496}},
                               {130.0, {30.006, 1031.328, 20.505, 4.233}},
                               {150.0, {19.960, 1030.856, 19.255, 3.717}}};
// The document's test frequencies (section 3.5), Hz.
const double kTestFrequencies_Hz[] = {0.01, 0.1, 0.2, 0.5, 1.0, 2.5, 10.0, 20.0, 25.0};

double value(const BurgersParameters& p, int k) {
  const double v[4] = {p.maxwellStiffness, p.maxwellViscosity, p.kelvinStiffness,
                       p.kelvinViscosity};
  return v[k];
}

BurgersFitTarget exactCurve(const BurgersParameters& p, double low_Hz, double high_Hz,
                            bool withPhase) {
  BurgersFitTarget target;
  for (int i = 0; i <= 40; ++i) {
    const double f = low_Hz * std::pow(high_Hz / low_Hz, i / 40.0);
    target.frequency_Hz.push_back(f);
    target.log10Modulus_MPa.push_back(std::log10(dynamicModulus(p, angularFrequency(f))));
    if (withPhase) {
      target.phaseFrequency_Hz.push_back(f);
      target.phaseAngle_rad.push_back(phaseAngle(p, angularFrequency(f)));
    }
  }
  return target;
}

TEST(BurgersFit, RoundTripOfTable31WithinOnePercent) {
  // Burgers → |E*| (eq. 3.16) → fit → the same Burgers, 1 % on each parameter. The window
  // 1e-4–100 Hz spans both the relaxation (η1/E1 ≈ 50 s) and the retardation (η2/E2 ≈ 0.2 s)
  // times, so that every element shows in |E*| alone.
  for (const auto& row : kSuperpave) {
    for (bool withPhase : {false, true}) {
      const BurgersFit fit = fitBurgers(exactCurve(row.parameters, 1e-4, 100.0, withPhase));
      for (int k = 0; k < 4; ++k) {
        EXPECT_NEAR(value(fit.parameters, k) / value(row.parameters, k), 1.0, 0.01)
            << "T = " << row.temperature_C << " °C, parameter " << k << ", phase " << withPhase;
      }
      EXPECT_GT(fit.statistics.rSquared, 0.999999);
    }
  }
}

TEST(BurgersFit, DocumentWindowWithPhaseWithinOnePercent) {
  // The document's window (0.01–25 Hz) with |E*| and δ of exact Burgers data: 1 % on each
  // parameter, every start of the multi-start included.
  const auto& row = kSuperpave[2];
  const BurgersFit withPhase = fitBurgers(exactCurve(row.parameters, 0.01, 25.0, true));
  for (int k = 0; k < 4; ++k) {
    EXPECT_NEAR(value(withPhase.parameters, k) / value(row.parameters, k), 1.0, 0.01) << k;
  }
}

DynamicModulusData table31Data(const TableRow& row) {
  DynamicModulusData data;
  data.source = "table 3.1";
  for (double f : kTestFrequencies_Hz) {
    const double omega = angularFrequency(f);
    data.points.push_back({row.temperature_C, f, dynamicModulus(row.parameters, omega),
                           phaseAngle(row.parameters, omega) * 180.0 / M_PI, 0});
  }
  return data;
}

TEST(BurgersFit, Table31MasterCurveRefitReturnsTheTable) {
  // Table 3.1's Superpave parameters → |E*| and δ (eq. 3.16, 3.13) at the document's test
  // frequencies and the table's temperature → sigmoidal master curve (eq. 3.23) fitted to |E*| →
  // master curve sampled over 0.01–25 Hz, plus the phase angles → Burgers fit → the table again.
  // The sigmoid is not exactly the Burgers curve; its misfit carries over: tolerance 2 %.
  for (const auto& row : kSuperpave) {
    const DynamicModulusData data = table31Data(row);
    const MasterCurveFit master = fitMasterCurve(data, {ShiftForm::None, row.temperature_C});
    EXPECT_GT(master.statistics.rSquared, 0.999);
    const BurgersFitTarget target =
        burgersTarget(master.curve, data, row.temperature_C, 0.01, 25.0);
    ASSERT_EQ(target.phaseFrequency_Hz.size(), 9u);
    const BurgersFit fit = fitBurgers(target);
    for (int k = 0; k < 4; ++k) {
      EXPECT_NEAR(value(fit.parameters, k) / value(row.parameters, k), 1.0, 0.02)
          << "T = " << row.temperature_C << " °C, parameter " << k;
    }
  }
}

TEST(BurgersFit, ModulusAloneLeavesTheMaxwellDashpotOpen) {
  // Without the phase angle, the sigmoid (which has a lower plateau) cannot carry the viscous
  // flow of the Maxwell dashpot, which changes |E*| by only ~1 % inside 0.01–25 Hz: E1, E2, η2
  // still come back within 2 %, while η1 is off by more than 50 % (measured: 2208 instead of
  // 1031 MPa·s). This documents a limit of the document's procedure, and the test fails if a
  // change makes the modulus-only route look better than it is.
  const auto& row = kSuperpave[2];
  DynamicModulusData data = table31Data(row);
  for (auto& p : data.points) p.phaseAngle_deg.reset();
  const MasterCurveFit master = fitMasterCurve(data, {ShiftForm::None, row.temperature_C});
  const BurgersFit fit =
      fitBurgers(burgersTarget(master.curve, data, row.temperature_C, 0.01, 25.0));
  for (int k : {0, 2, 3}) {
    EXPECT_NEAR(value(fit.parameters, k) / value(row.parameters, k), 1.0, 0.02) << k;
  }
  EXPECT_GT(std::abs(fit.parameters.maxwellViscosity / row.parameters.maxwellViscosity - 1.0), 0.5);
}

}  // namespace
}  // namespace hmadem::rheology
