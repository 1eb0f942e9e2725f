// ForcedPlate (the vibratory compactor's head, chapter 5 of the founding document, figure 5.2).
// 1. A free head (touching nothing) integrates F(t) = F_s + F_v sin(2πft) as a rigid body of
//    inertia S m: v(t) = −∫F dt / (S m) (− g t with its weight), F held over each step at its value
//    at the step's start, i.e. the midpoint-rule integral over [−Δt/2, t − Δt/2], within the
//    midpoint rule's error bound t Δt² max|F''| / 24 / (S m).
// 2. On a rigid support (nine fixed spheres with stiff linear contacts, natural frequency 36× the
//    vibration) the reaction the support carries is F(t): a least-squares fit of mean + a sin +
//    b cos over 20 cycles must give the mean F_s (+ m g) and the amplitude F_v within 1 %.

#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>

#include "../support/scene_builders.hpp"
#include "hmadem/control/forced_plate.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

constexpr double kFrequency = 60.0;    // 3600 vpm
constexpr double kStatic = 7309.0;     // 413.64 kPa on the 150 mm head
constexpr double kAmplitude = 4450.0;  // eccentric setting 2, two vibrators
constexpr double kMass = 50.0;

control::VibrationForce vibration() {
  control::VibrationForce f;
  f.static_N = kStatic;
  f.amplitude_N = kAmplitude;
  f.frequency_Hz = kFrequency;
  return f;
}

TEST(ForcedPlate, FreeHeadFollowsTheForceFunction) {
  for (const double scale : {1.0, 4.0}) {
    for (const bool weight : {false, true}) {
      const double dt = 1.0 / (kFrequency * 2000.0);
      Scene scene = testing::emptyScene(dt);
      // One fixed particle far away so that the engine has something to integrate.
      const std::size_t p = scene.particles.addSphere(Vec3(0.0, 0.0, -1.0), 0.005, 2650.0);
      scene.particles.flags[p] |= kFixed;
      scene.particleLaw = testing::linearLaw(1e6, 0.5, 0.0);
      scene.wallLaw = scene.particleLaw;
      scene.walls.push_back(makePlane(Vec3(0.0, 0.0, 1.0), -Vec3::UnitZ(), "head"));
      Simulation sim(std::move(scene));
      control::ForcedPlateParameters parameters;
      parameters.mass_kg = kMass;
      parameters.inertialMassScale = scale;
      parameters.weight = weight;
      parameters.gravity_m_s2 = 9.81;
      sim.addWallDriver(control::ForcedPlate(0, parameters, vibration()));
      const double inertia = scale * kMass, omega = 2.0 * kPi * kFrequency;
      for (int step = 1; step <= 5000; ++step) {  // 2.5 cycles
        sim.step();
        const double t = step * dt;
        // F is held constant over each step from its value at the step's start (section 5.3 of
        // the document), so v is the midpoint-rule integral of F over [−Δt/2, t − Δt/2].
        double expected = -(
            kStatic * t +
            kAmplitude * (std::cos(-0.5 * omega * dt) - std::cos(omega * (t - 0.5 * dt))) / omega);
        if (weight) expected -= kMass * 9.81 * t;
        expected /= inertia;
        // Midpoint-rule error bound t Δt² max|F''| / 24.
        const double bound = t * dt * dt * kAmplitude * omega * omega / (24.0 * inertia) + 1e-12;
        ASSERT_NEAR(sim.scene().walls[0].velocity.z(), expected, bound)
            << "step " << step << ", scale " << scale << ", weight " << weight;
        ASSERT_EQ(sim.scene().walls[0].velocity.x(), 0.0);
        ASSERT_EQ(sim.scene().walls[0].velocity.y(), 0.0);
      }
    }
  }
}

struct Fit {
  double mean = 0.0, amplitude = 0.0;
};

// Least squares of F ≈ c + a sin ωt + b cos ωt.
Fit fitSine(const std::vector<double>& t, const std::vector<double>& f, double omega) {
  Eigen::MatrixXd a(static_cast<Eigen::Index>(t.size()), 3);
  Eigen::VectorXd y(static_cast<Eigen::Index>(t.size()));
  for (std::size_t i = 0; i < t.size(); ++i) {
    const auto r = static_cast<Eigen::Index>(i);
    a(r, 0) = 1.0;
    a(r, 1) = std::sin(omega * t[i]);
    a(r, 2) = std::cos(omega * t[i]);
    y(r) = f[i];
  }
  const Eigen::Vector3d c = a.colPivHouseholderQr().solve(y);
  return {c(0), std::hypot(c(1), c(2))};
}

TEST(ForcedPlate, RigidSupportCarriesTheForceFunction) {
  for (const bool weight : {false, true}) {
    constexpr double kRadius = 0.005, kStiffness = 1e9;  // 9 contacts: ω_n = 13,400 rad/s
    const double dt = 1.0 / (kFrequency * 2000.0);
    Scene scene = testing::emptyScene(dt);
    scene.particleLaw = testing::linearLaw(kStiffness, 0.5, 0.0);
    scene.wallLaw = scene.particleLaw;
    for (int a = -1; a <= 1; ++a) {
      for (int b = -1; b <= 1; ++b) {
        const std::size_t p = scene.particles.addSphere(
            Vec3(3.0 * kRadius * a, 3.0 * kRadius * b, kRadius), kRadius, 2650.0);
        scene.particles.flags[p] |= kFixed;
      }
    }
    // The head starts at rest where the nine contacts carry the static load.
    const double load = kStatic + (weight ? kMass * 9.81 : 0.0);
    const double overlap = load / (9.0 * kStiffness);
    scene.walls.push_back(
        makePlane(Vec3(0.0, 0.0, 2.0 * kRadius - overlap), -Vec3::UnitZ(), "head"));
    Simulation sim(std::move(scene));
    control::ForcedPlateParameters parameters;
    parameters.mass_kg = kMass;
    parameters.weight = weight;
    parameters.gravity_m_s2 = 9.81;
    const control::ForcedPlate head(0, parameters, vibration());
    sim.addWallDriver(head);
    std::vector<double> times, reactions;
    const double period = 1.0 / kFrequency;
    while (sim.scene().time < 30.0 * period) {
      const double t = sim.scene().time;
      sim.step();
      if (t >= 10.0 * period) {  // after the start-up transient
        times.push_back(t);
        reactions.push_back(head.reaction_N(sim.scene()));
      }
    }
    const Fit fit = fitSine(times, reactions, 2.0 * kPi * kFrequency);
    EXPECT_NEAR(fit.mean, load, 0.01 * load) << "weight " << weight;                   // 1 %
    EXPECT_NEAR(fit.amplitude, kAmplitude, 0.01 * kAmplitude) << "weight " << weight;  // 1 %
    std::printf(
        "rigid support (weight %d): mean %.2f N (expected %.2f), amplitude %.2f N "
        "(expected %.2f)\n",
        weight ? 1 : 0, fit.mean, load, fit.amplitude, kAmplitude);
  }
}

}  // namespace
}  // namespace hmadem
