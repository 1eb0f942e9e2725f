// KneadingRow on a rigid support: four plates, each resting on one fixed sphere (a stiff elastic
// contact), under the APA wheel schedule. The plate the wheel is over must carry the wheel load
// and every other plate its rest load: after the servo has caught up (the first 20 % of each
// plate's time under the wheel), within 1 % of the wheel load at every step, and the side faces
// must move with their plate.

#include <gtest/gtest.h>

#include <cmath>

#include "../support/scene_builders.hpp"
#include "hmadem/control/kneading_row.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

TEST(KneadingRow, LoadedPlateCarriesTheWheelLoadOthersTheirRestLoad) {
  constexpr int kPlates = 4;
  constexpr double kRadius = 0.005, kWidth = 0.01905, kStiffness = 1e6;
  constexpr double kWheel = 1143.0, kRest = 11.0;
  const double dt = 1e-5;
  Scene scene = testing::emptyScene(dt);
  // Elastic (restitution 1): the servo rule sees k only, and a contact dashpot c adds c/Δt to
  // the force change per step (gain · (1 + c/(kΔt)) must stay below 2).
  scene.particleLaw = testing::linearLaw(kStiffness, 1.0, 0.0);
  scene.wallLaw = scene.particleLaw;
  std::vector<control::KneadingPlate> plates(kPlates);
  const double x0 = -0.5 * kWidth * kPlates;
  for (int i = 0; i < kPlates; ++i) {
    const double centre = x0 + (i + 0.5) * kWidth;
    const std::size_t p = scene.particles.addSphere(Vec3(centre, 0.0, kRadius), kRadius, 2650.0);
    scene.particles.flags[p] |= kFixed;
    plates[static_cast<std::size_t>(i)].face = scene.walls.size();
    scene.walls.push_back(makePlate(Vec3(centre, 0.0, 2.0 * kRadius), -Vec3::UnitZ(), Vec3::UnitX(),
                                    0.5 * kWidth, 0.05, false, "plate"));
  }
  // One side face on plate 1, to check that it follows its plate.
  plates[1].sides.push_back(scene.walls.size());
  scene.walls.push_back(makePlate(Vec3(x0 + kWidth, 0.0, 0.05), -Vec3::UnitX(), Vec3::UnitY(), 0.05,
                                  0.04, false, "side"));
  Simulation sim(std::move(scene));
  control::KneadingRowParameters parameters;
  parameters.wheelLoad_N = kWheel;
  parameters.restLoad_N = kRest;
  parameters.seatLoad_N = kRest;
  parameters.plateArea_m2 = kWidth * 0.1;
  parameters.contactStiffness_N_per_m = kStiffness;
  parameters.rowStart_m = x0;
  parameters.plateWidth_m = kWidth;
  parameters.wheel.cyclePeriod_s = 0.08;  // 10 ms (1000 steps) per plate
  parameters.wheel.startTime_s = 0.01;
  const control::KneadingRow row(plates, parameters);
  sim.addWallDriver(row);
  const double perPlate = parameters.wheel.cyclePeriod_s / (2.0 * kPlates);
  int checked = 0;
  double worst = 0.0;
  while (sim.scene().time < parameters.wheel.startTime_s + 2.0 * parameters.wheel.cyclePeriod_s) {
    const double t = sim.scene().time;
    sim.step();
    const Scene& s = sim.scene();
    EXPECT_EQ(s.walls[plates[1].sides[0]].velocity, s.walls[plates[1].face].velocity);
    if (t < parameters.wheel.startTime_s) continue;
    const double into = std::fmod(t - parameters.wheel.startTime_s, perPlate);
    if (into < 0.2 * perPlate) continue;  // the servo catching up after the wheel moved on
    const int under = row.parameters().wheel.plateUnderWheel(t);
    for (int i = 0; i < kPlates; ++i) {
      const double expected = i == under ? kWheel : kRest;
      const double error = std::abs(row.load_N(s, i) - expected);
      worst = std::max(worst, error);
      ASSERT_LT(error, 0.01 * kWheel)
          << "plate " << i << " at t = " << t << " (wheel over " << under << ")";
    }
    ++checked;
  }
  EXPECT_GT(checked, 10000);
  std::printf("worst load error %.3g N of %.0f N over %d steps\n", worst, kWheel, checked);
}

}  // namespace
}  // namespace hmadem
