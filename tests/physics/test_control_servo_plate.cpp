// ServoPlate (appendix C of the founding document) on an elastic pack: 4 × 4 columns of three
// equal spheres standing in a box that fits them exactly, loaded by a servo-driven top platen. The
// columns carry the load axially, so the servo must find the platen position where the linear
// contacts carry exactly p·A. Checks: the mean pressure over the last 1000 steps within ±2 % of the
// target, every step of that window within ±2 %, and again after the target is doubled.
// With the mastic's pore pressure (mix/mastic_pores.hpp) the platen stops where the mastic fills
// the pores, at the height where the contacts and the pressure together carry p·A (closed form).

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "../support/scene_builders.hpp"
#include "hmadem/control/ram_plate.hpp"
#include "hmadem/control/servo_plate.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/motion/time_step.hpp"

namespace hmadem {
namespace {

constexpr double kRadius = 0.0025, kStiffness = 1e5;
constexpr double kSide = 8.0 * kRadius;  // 4 columns a side

struct Window {
  double mean = 0.0, min = 1e300, max = -1e300;
};

Window holdPressure(Simulation& sim, const control::ServoPlate& servo, int settleSteps,
                    int windowSteps) {
  for (int s = 0; s < settleSteps; ++s) sim.step();
  Window w;
  for (int s = 0; s < windowSteps; ++s) {
    sim.step();
    const double p = servo.pressure_Pa(sim.scene());
    w.mean += p / windowSteps;
    w.min = std::min(w.min, p);
    w.max = std::max(w.max, p);
  }
  return w;
}

Simulation columnPack() {
  Scene scene = testing::emptyScene(0.0, Vec3::Zero(), 0.3);
  scene.particleLaw = testing::linearLaw(kStiffness, 0.5, 0.0);
  scene.wallLaw = scene.particleLaw;
  for (int a = 0; a < 4; ++a) {
    for (int b = 0; b < 4; ++b) {
      for (int c = 0; c < 3; ++c) {
        const Vec3 x(kRadius * (2 * a + 1) - 0.5 * kSide, kRadius * (2 * b + 1) - 0.5 * kSide,
                     kRadius * (2 * c + 1));
        scene.particles.addSphere(x, kRadius, 2650.0);
      }
    }
  }
  // The box holds the columns upright (frictionless columns of spheres buckle otherwise).
  scene.walls.push_back(makeBox(kSide, kSide, 0.05, Vec3::Zero(), "box"));
  scene.walls.push_back(
      makePlane(Vec3(0.0, 0.0, 6.0 * kRadius + 0.001), -Vec3::UnitZ(), "top platen"));
  scene.dt = criticalTimeStep(scene.particles, {scene.particleLaw, &scene.wallLaw},
                              scene.inertialMassScale, 0.2);
  return Simulation(std::move(scene));
}

// The servo of these tests: the pack's cross-section, 100 mm/s cap.
control::ServoPlateParameters packServo(double pressure_kPa) {
  control::ServoPlateParameters p;
  p.pressure_kPa = pressure_kPa;
  p.area_m2 = kSide * kSide;
  p.maxSpeed_mm_s = 100.0;
  return p;
}

// The pack seated by a servo with `p` over 20,000 steps, handed on as a new simulation without
// that servo's driver (it stays with the first simulation).
Simulation seatedPack(const control::ServoPlateParameters& p) {
  Simulation sim = columnPack();
  sim.addWallDriver(control::ServoPlate(1, p));
  holdPressure(sim, control::ServoPlate(1, p), 20000, 10);
  Scene scene = sim.scene();
  return Simulation(std::move(scene));
}

// The mean and every step of the window within ±2 % of the target (Pa).
void expectWithinTwoPercent(const Window& w, double target) {
  EXPECT_NEAR(w.mean, target, 0.02 * target);
  EXPECT_GT(w.min, 0.98 * target);
  EXPECT_LT(w.max, 1.02 * target);
}

TEST(ServoPlate, HoldsThePressureOnAnElasticPack) {
  Simulation sim = columnPack();
  const control::ServoPlateParameters p = packServo(100.0);
  const control::ServoPlate servo(1, p);
  sim.addWallDriver(servo);
  expectWithinTwoPercent(holdPressure(sim, servo, 20000, 1000), 1e5);
  // The platen stands where 16 columns of two particle contacts and two wall contacts in series
  // carry the force: 4 springs of k in series per column, so a shortening of 4 F / (16 k).
  const double shortening = 4.0 * p.targetForce_N() / (16.0 * kStiffness);
  EXPECT_NEAR(sim.scene().walls[1].pose.position.z(), 6.0 * kRadius - shortening,
              0.02 * shortening);  // 2 % of the shortening
}

TEST(ServoPlate, FollowsAStepInTheTarget) {
  // A second servo with twice the target takes over from the seating one.
  Simulation doubled = seatedPack(packServo(100.0));
  const control::ServoPlate servo(1, packServo(200.0));
  doubled.addWallDriver(servo);
  expectWithinTwoPercent(holdPressure(doubled, servo, 20000, 1000), 2e5);
}

TEST(ServoPlate, AdvancesAtTheSpeedCapWithoutContacts) {
  Simulation sim = columnPack();
  control::ServoPlateParameters p;
  p.area_m2 = kSide * kSide;
  p.maxSpeed_mm_s = 10.0;
  sim.addWallDriver(control::ServoPlate(1, p));
  const double z0 = sim.scene().walls[1].pose.position.z();
  for (int s = 0; s < 10; ++s) sim.step();
  EXPECT_NEAR(z0 - sim.scene().walls[1].pose.position.z(), 10e-3 * 10 * sim.scene().dt,
              1e-12);  // rounding only
}

// With a strain-rate cap and no contact the platen closes as h' = −ε̇·h: after n steps of the
// explicit update h_n = h_0·(1 − ε̇Δt)^n exactly (the cap is applied to the height at each step).
TEST(ServoPlate, StrainRateCapClosesExponentiallyWithoutContacts) {
  Simulation sim = columnPack();
  control::ServoPlateParameters p;
  p.area_m2 = kSide * kSide;
  p.maxSpeed_mm_s = 1e3;      // far above the strain-rate cap, so only that one acts
  p.maxStrainRate_1_s = 2.0;  // 1/s
  sim.addWallDriver(control::ServoPlate(1, p));
  const double h0 = sim.scene().walls[1].pose.position.z();
  const double dt = sim.scene().dt;
  const int steps = 10;
  for (int s = 0; s < steps; ++s) sim.step();
  const double expected = h0 * std::pow(1.0 - 2.0 * dt, steps);
  EXPECT_NEAR(sim.scene().walls[1].pose.position.z(), expected, 1e-12);  // rounding only
}

// The strain-rate cap slows the closing only. Held at 200 kPa, the pack is unloaded to 100 kPa
// under a cap of 1e-3 1/s: opening at the cap (16 µm/s at h = 16 mm) the platen would need about
// 6 s, 3.9e5 steps, to rise the 0.1 mm the columns lengthen by; it opens at the servo's own rate
// instead and holds the new target within ±2 % after 20,000 steps, as on the first loading.
TEST(ServoPlate, StrainRateCapSlowsTheClosingOnly) {
  Simulation unloaded = seatedPack(packServo(200.0));
  control::ServoPlateParameters p = packServo(100.0);
  p.maxStrainRate_1_s = 1e-3;
  const control::ServoPlate servo(1, p);
  unloaded.addWallDriver(servo);
  expectWithinTwoPercent(holdPressure(unloaded, servo, 20000, 1000), 1e5);
}

// RamPlate without contacts: a mass M under the target force F. The symplectic Euler step gives
// v_n = n·Δt·F/M and a fall of Δt²·(F/M)·n(n+1)/2 after n steps, exactly.
TEST(RamPlate, FallsUnderTheTargetForceWithoutContacts) {
  Simulation sim = columnPack();
  const control::ServoPlateParameters p = packServo(100.0);  // its 100 mm/s guard is not reached
  const control::RamPlate ram(control::ServoPlate(1, p), 2.0);
  sim.addWallDriver(ram);
  const double z0 = sim.scene().walls[1].pose.position.z();
  const double dt = sim.scene().dt;
  const int n = 10;
  for (int s = 0; s < n; ++s) sim.step();
  const double a = p.targetForce_N() / 2.0;
  EXPECT_NEAR(z0 - sim.scene().walls[1].pose.position.z(), dt * dt * a * n * (n + 1) / 2.0,
              1e-15);  // rounding only
  EXPECT_NEAR(-sim.scene().walls[1].velocity.z(), n * dt * a, 1e-12);
}

// Seated by the servo at 100 kPa, the pack is handed to a ram of 0.05 kg. It rings on the columns
// (16k/4 = 4e5 N/m) at about 450 Hz, 270 steps of 8.3 µs a period, lightly damped by the contacts.
// Over 10,000 steps (37 periods) its load's mean is the target within ±0.5 % (momentum balance:
// only M·Δv over the window separates them), and the platen's mean height is where the columns
// carry the target, within 2 % of the shortening as for the servo.
TEST(RamPlate, HoldsTheMeanPressureOnAnElasticPack) {
  const control::ServoPlateParameters p = packServo(100.0);
  Simulation pressed = seatedPack(p);
  const control::ServoPlate servo(1, p);
  pressed.addWallDriver(control::RamPlate(servo, 0.05));
  double height = 0.0;
  Window w;
  const int steps = 10000;
  for (int s = 0; s < steps; ++s) {
    pressed.step();
    w.mean += servo.pressure_Pa(pressed.scene()) / steps;
    height += pressed.scene().walls[1].pose.position.z() / steps;
  }
  EXPECT_NEAR(w.mean, 1e5, 0.005 * 1e5);  // ±0.5 %
  const double shortening = 4.0 * p.targetForce_N() / (16.0 * kStiffness);
  EXPECT_NEAR(height, 6.0 * kRadius - shortening, 0.02 * shortening);
}

// The columns' mastic fills the box at h_full = 6R − 0.3·s, s the elastic shortening under the
// target alone: the platen stops above the height the contacts would give, where the columns
// (16 in parallel, four springs of k in series each) and the pore pressure carry the target:
//   a·(6R − h) + K·A·(V_c(1 + r) − (1 − f)·A·h)/(V_c·r) = F,   a = 16k/4.
// Tolerance: 1 % of s on the height, 2 % on the total pressure (the servo's band) and on u.
TEST(ServoPlate, TheMasticsPorePressureStopsThePlatenWhereThePoresAreFull) {
  for (const double floor_pct : {0.0, 1.0}) {
    Simulation sim = columnPack();
    control::ServoPlateParameters p;
    p.pressure_kPa = 100.0;
    p.area_m2 = kSide * kSide;
    p.maxSpeed_mm_s = 100.0;
    const double coarse = 48.0 * 4.0 / 3.0 * M_PI * std::pow(kRadius, 3);
    const double a = 16.0 * kStiffness / 4.0;
    const double shortening = p.targetForce_N() / a;
    const double full = 6.0 * kRadius - 0.3 * shortening;
    const double f = 0.01 * floor_pct;
    const double r = ((1.0 - f) * p.area_m2 * full - coarse) / coarse;  // V_mastic / V_c
    p.pores.pores.ratios = {r, 0.0};
    p.pores.pores.floorAirVoids_pct = floor_pct;
    p.pores.pores.bulkModulus_GPa = 0.01;  // soft, so the closed form's height differs from full
    p.pores.coarseVolume_m3 = coarse;
    const control::ServoPlate servo(1, p);
    sim.addWallDriver(servo);
    const Window w = holdPressure(sim, servo, 20000, 1000);
    const double target = p.pressure_kPa * 1e3;
    EXPECT_NEAR(w.mean, target, 0.02 * target) << floor_pct;  // total pressure, ±2 %
    const double K = p.pores.pores.bulkModulus_GPa * 1e9;
    const double b = K * p.area_m2 / (coarse * r);
    const double h = (a * 6.0 * kRadius + b * coarse * (1.0 + r) - p.targetForce_N()) /
                     (a + b * (1.0 - f) * p.area_m2);
    ASSERT_LT(h, full);
    ASSERT_GT(h, 6.0 * kRadius - shortening);  // the pores stop it above the elastic height
    EXPECT_NEAR(sim.scene().walls[1].pose.position.z(), h, 0.01 * shortening) << floor_pct;
    const double u = K * (coarse * (1.0 + r) - (1.0 - f) * p.area_m2 * h) / (coarse * r);
    EXPECT_NEAR(servo.porePressure_Pa(sim.scene()), u, 0.02 * u) << floor_pct;
  }
}

}  // namespace
}  // namespace hmadem
