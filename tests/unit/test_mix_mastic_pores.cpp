// The mastic's pore pressure (mix/mastic_pores.hpp): zero while the pores between the stones hold
// the mastic, u = K·(V_mastic − V_pores)/V_mastic beyond, and its slope for the servo; the air
// share of the pores the film's outflow goes into. Exact
// arithmetic on chosen volumes: the tolerances are rounding.

#include <gtest/gtest.h>

#include "hmadem/mix/mastic_pores.hpp"

namespace hmadem::mix {
namespace {

// A specimen of 1 m³ of coarse stones with 0.6 of fine aggregate and 0.25 of binder per volume of
// stone: the mastic fills the pores at a specimen volume of 1.85 m³ (eq. 4-1 at V_v = 0).
MasticPores mastic(double floor_pct = 0.0) {
  MasticPores pores;
  pores.ratios = {0.6, 0.25};
  pores.bulkModulus_GPa = 2.0;
  pores.floorAirVoids_pct = floor_pct;
  return pores;
}

TEST(MasticPores, NoPressureWhileThePoresHoldTheMastic) {
  EXPECT_EQ(masticPorePressure_Pa(mastic(), 1.0, 2.5), 0.0);
  EXPECT_EQ(masticPorePressure_Pa(mastic(), 1.0, 1.85), 0.0);  // just full
  EXPECT_EQ(masticPoreStiffness_Pa_per_m3(mastic(), 1.0, 2.5), 0.0);
}

TEST(MasticPores, TheMasticsBulkModulusBeyond) {
  // 1 % of the mastic's 0.85 m³ squeezed: u = K · 0.01.
  const double v = 1.85 - 0.01 * 0.85;
  EXPECT_NEAR(masticPorePressure_Pa(mastic(), 1.0, v), 2e9 * 0.01, 1e-3);
  // −du/dV = K / V_mastic, and a finite difference of u agrees.
  EXPECT_NEAR(masticPoreStiffness_Pa_per_m3(mastic(), 1.0, v), 2e9 / 0.85, 1e-3);
  const double h = 1e-6;
  const double slope =
      (masticPorePressure_Pa(mastic(), 1.0, v - h) - masticPorePressure_Pa(mastic(), 1.0, v + h)) /
      (2.0 * h);
  EXPECT_NEAR(slope, 2e9 / 0.85, 1e-6 * 2e9 / 0.85);
}

TEST(MasticPores, TheFloorIsAirTheMasticCannotFill) {
  // With 2 % of trapped air the pores are full at 1.85 / 0.98 m³.
  const double full = 1.85 / 0.98;
  EXPECT_EQ(masticPorePressure_Pa(mastic(2.0), 1.0, full * (1.0 + 1e-12)), 0.0);
  EXPECT_GT(masticPorePressure_Pa(mastic(2.0), 1.0, full * (1.0 - 1e-6)), 0.0);
  // The pressure scales with the volume lost below the full one: dV·0.98 / V_mastic of strain.
  EXPECT_NEAR(masticPorePressure_Pa(mastic(2.0), 1.0, full - 0.01), 2e9 * 0.0098 / 0.85, 1e-3);
}

TEST(MasticPores, CompressionAllowanceIsOneMegapascalOverK) {
  EXPECT_NEAR(masticCompressionAllowance_pct(mastic()), 0.05, 1e-15);  // 100 · 1 MPa / 2 GPa
}

TEST(MasticPores, TheAirShareOfThePores) {
  // 2.5 m³ hold 1.5 m³ of pores, 0.85 of them mastic: 0.65 / 1.5 air.
  EXPECT_NEAR(poreAirShare(mastic(), 1.0, 2.5), 0.65 / 1.5, 1e-15);
  EXPECT_NEAR(poreAirShare(mastic(), 1.0, 1.85), 0.0, 1e-15);  // just full: the pressure starts
  EXPECT_EQ(poreAirShare(mastic(), 1.0, 1.5), 0.0);            // squeezed beyond: still none
  EXPECT_EQ(poreAirShare(mastic(), 1.0, 0.9), 0.0);            // no pores at all
  // The floor's trapped air is no room: with 2 %, 0.98·2.5 − 1 = 1.45 m³ of pores.
  EXPECT_NEAR(poreAirShare(mastic(2.0), 1.0, 2.5), 0.6 / 1.45, 1e-15);
  MasticPores none;
  none.ratios = {0.0, 0.0};
  EXPECT_EQ(poreAirShare(none, 1.0, 2.0), 1.0);  // no mastic: the pores are all air
}

TEST(MasticPores, NoMasticNoPressure) {
  MasticPores none;
  none.ratios = {0.0, 0.0};
  EXPECT_EQ(masticPorePressure_Pa(none, 1.0, 0.5), 0.0);
  EXPECT_EQ(masticPoreStiffness_Pa_per_m3(none, 1.0, 0.5), 0.0);
}

}  // namespace
}  // namespace hmadem::mix
