// A polydisperse gradation (the Superpave 19 mm example above a 9.5 mm cut-off: 9.5–25 mm) poured
// (specimen 150 × 300 mm) into a 150 mm mold and settled: every particle stays in the mold, the
// particle mass equals the coarse-aggregate mass the mix asks for, and the bulk solid fraction
// (away from the wall and the free surface, from exact volumes) is that of a random packing of
// frictional spheres with a narrow size spread, 0.55–0.66 (Scott 1960 loose/dense limits, raised a
// little by polydispersity).

#include <gtest/gtest.h>

#include <fstream>

#include "../support/packing_measures.hpp"
#include "../support/scenario_scene.hpp"
#include "hmadem/engine/simulation.hpp"
#include "hmadem/mix/mix_file.hpp"
#include "hmadem/mix/specimen.hpp"

namespace hmadem {

TEST(SettleMix, PolydisperseGradationPacksRandomlyAndKeepsItsMass) {
  {
    std::ifstream in(std::string(HMADEM_SOURCE_DIR) + "/examples/mixes/superpave-19.toml");
    std::ofstream out("superpave-19-cut-9.5.toml");
    std::string line;
    // Coarser cut-off (9.5 mm) and a taller specimen (300 mm): about a thousand particles, a
    // column tall enough for a bulk region away from the floor and the free surface.
    while (std::getline(in, line)) {
      if (line.rfind("cutoff_mm", 0) == 0) line = "cutoff_mm = 9.5";
      if (line.rfind("height_mm", 0) == 0) line = "height_mm = 300.0";
      out << line << "\n";
    }
  }
  const std::string scenario = R"(
[scenario]
seed = 9
[mold]
diameter_mm = 150.0
height_mm = 400.0
[mix]
file = "superpave-19-cut-9.5.toml"
[contact]
normal_stiffness_N_per_m = 5.0e4
friction = 0.5
)";
  const mix::Mix mixFile = mix::readMixFile("superpave-19-cut-9.5.toml");
  mix::SpecimenTarget target = *mixFile.specimen;
  const mix::SpecimenParticles expected = mix::specimenParticles(mixFile.design, target);

  Simulation sim(testing::sceneFromScenario(scenario, "settle-mix.toml"));
  const Particles& p = sim.scene().particles;
  double mass = 0.0, largest = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mass += p.mass[i];
    largest = std::max(largest, p.mass[i]);
  }
  // Mass balance: within one (largest) particle of the gradation's coarse mass.
  EXPECT_NEAR(mass, expected.coarseMass_kg, largest);
  EXPECT_GT(p.size(), 300u);

  sim.run(static_cast<std::uint64_t>(1.0 / sim.scene().dt));
  const double top = testing::packingTop(p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_LT(std::hypot(p.position[i].x(), p.position[i].y()), 0.075) << "left the mold";
    ASSERT_GT(p.position[i].z() - p.radius[i], -1e-3) << "fell through the bottom";
  }
  const double dMax = 0.025;
  const double rho = 0.075 - dMax, zLo = dMax, zHi = top - 1.5 * dMax;
  ASSERT_GT(zHi - zLo, 2.0 * dMax);
  const double fraction = testing::cylinderSolidFraction(p, rho, zLo, zHi);
  EXPECT_GT(fraction, 0.55);
  EXPECT_LT(fraction, 0.66);
  std::cout << "bulk solid fraction " << fraction << " of " << p.size() << " particles\n";
}

}  // namespace hmadem
