// A monodisperse packing poured into a cylinder and settled under gravity reaches a random
// packing: its bulk solid fraction (away from the wall, floor and free surface, from exact
// sphere–cylinder–slab volumes) lies in 0.55–0.64 (random loose to random close packing with
// friction 0.5; Scott 1960, Onoda & Liniger 1990, whose loosest random packing is 0.555). Twelve
// realizations of this pour (seeds 1–6, two particle numberings) gave 0.554–0.572.

#include <gtest/gtest.h>

#include "../support/packing_measures.hpp"
#include "../support/scenario_scene.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/engine/simulation.hpp"

namespace hmadem {

TEST(Settle, MonodispersePackingInACylinderIsRandomlyPacked) {
  const std::string scenario = R"(
[scenario]
seed = 5
[mold]
diameter_mm = 100.0
height_mm = 400.0
[particles]
count = 1500
diameter_min_mm = 10.0
diameter_max_mm = 10.0
[contact]
normal_stiffness_N_per_m = 2.0e4
friction = 0.5
)";
  Simulation sim(testing::sceneFromScenario(scenario, "settle-test.toml"));
  const double dt = sim.scene().dt;
  sim.run(static_cast<std::uint64_t>(0.8 / dt));
  const Particles& p = sim.scene().particles;

  const double top = testing::packingTop(p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    ASSERT_LT(std::hypot(p.position[i].x(), p.position[i].y()), 0.05) << "particle left the mold";
    ASSERT_GT(p.position[i].z(), 0.0);
  }
  const double d = 0.010;
  const double rho = 0.05 - 2.0 * d, zLo = 2.0 * d, zHi = top - 3.0 * d;
  ASSERT_GT(zHi - zLo, 4.0 * d);
  const double fraction = testing::cylinderSolidFraction(p, rho, zLo, zHi);
  EXPECT_GT(fraction, 0.55);
  EXPECT_LT(fraction, 0.64);
  EXPECT_LT(sim.kineticEnergy(), 1e-4 * 1500 * p.mass[0] * 9.81 * d) << "not at rest";
}

}  // namespace hmadem
