// The two film thicknesses of a mix (mix/film_thickness.hpp): the binder film by the surface-area
// method against a hand calculation, and the mastic shell against its closed form and its own
// volume equation.

#include <gtest/gtest.h>

#include <cmath>

#include "hmadem/mix/film_thickness.hpp"

namespace hmadem::mix {
namespace {

Gradation fullGradation() {
  return Gradation({19.0, 12.5, 9.5, 4.75, 2.36, 1.18, 0.6, 0.3, 0.15, 0.075},
                   {100.0, 95.0, 85.0, 60.0, 40.0, 28.0, 20.0, 13.0, 8.0, 5.0});
}

TEST(FilmThickness, SurfaceAreaByTheFactorsPerSieve) {
  // 0.41 + 0.41·0.60 + 0.82·0.40 + 1.64·0.28 + 2.87·0.20 + 6.14·0.13 + 12.29·0.08 + 32.77·0.05
  EXPECT_NEAR(*aggregateSurfaceArea_m2_per_kg(fullGradation()), 5.4371, 1e-12);
}

TEST(FilmThickness, BinderFilmOfADenseMixIsAboutTenMicrometres) {
  MixDesign mix;
  mix.gradation = fullGradation();
  mix.binderContent_pct = 5.0;  // no G_mm: no absorption, P_be = P_b
  // T_F = 1000·5 / (95·1.03·5.4371) µm
  EXPECT_NEAR(*binderFilmThickness_um(mix), 5000.0 / (95.0 * 1.03 * 5.4371), 1e-9);
}

TEST(FilmThickness, NoBinderFilmWithoutTheFinestSieve) {
  MixDesign mix;
  mix.gradation = Gradation({19.0, 12.5, 4.75, 2.36}, {100.0, 90.0, 50.0, 30.0});
  EXPECT_FALSE(binderFilmThickness_um(mix).has_value());
}

TEST(FilmThickness, ShellOfEqualSpheresHasItsClosedForm) {
  const std::vector<double> radii(50, 2e-3);
  const double m = 0.54;  // the Superpave mix at 2.36 mm: V_mastic / V_CA
  EXPECT_NEAR(masticShellThickness_m(radii, m), 2e-3 * (std::cbrt(1.0 + m) - 1.0), 1e-15);
}

TEST(FilmThickness, ShellOfMixedSizesHoldsTheMasticVolume) {
  const std::vector<double> radii{1.2e-3, 2e-3, 3.5e-3, 6e-3, 9.5e-3, 12.5e-3};
  const double m = 0.3;
  const double t = masticShellThickness_m(radii, m);
  double shells = 0.0, cores = 0.0;
  for (const double r : radii) {
    shells += std::pow(r + t, 3) - r * r * r;
    cores += r * r * r;
  }
  EXPECT_NEAR(shells / cores, m, 1e-12);
  // Thinner than the thin-shell estimate V/S (which ignores the shell's own curvature).
  double surface = 0.0;
  for (const double r : radii) surface += 3.0 * r * r;
  EXPECT_LT(t, m * cores / surface);
  EXPECT_EQ(masticShellThickness_m({}, m), 0.0);
}

}  // namespace
}  // namespace hmadem::mix
