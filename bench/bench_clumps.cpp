// Cost of a step with clumps against spheres (issue 8): the same poured bed of 1,000 grains of 8
// and 10 mm in a box, as spheres, as 2:1 clumps (3 members) and as 3:1 clumps (5 members), each
// clump with the equivalent diameter of the sphere it replaces. The bed is poured for 0.4 s (it
// lies in the box, a few grains still moving) before timing, so the timed steps are those of a
// dense bed. Reported per grain-step and per member-sphere-step.
//   build/<dir>/bench/bench_clumps

#include <benchmark/benchmark.h>

#include <random>

#include "hmadem/engine/clump_builder.hpp"
#include "hmadem/engine/simulation.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/motion/time_step.hpp"

namespace {

using namespace hmadem;

constexpr int kSide = 10;  // 10 × 10 × 10 grains
constexpr double kSpacing = 0.022;

Simulation pouredBed(double aspect) {
  Scene scene;
  scene.gravity = Vec3(0, 0, -9.81);
  LinearLawParameters law;
  law.normalStiffness_N_per_m = 5e3;
  law.restitution = 0.3;
  law.friction = 0.5;
  scene.particleLaw = LinearLaw(law);
  scene.wallLaw = scene.particleLaw;
  scene.walls.push_back(makeBox(kSide * kSpacing, kSide * kSpacing, 1.0));
  std::mt19937_64 rng(8);
  std::uniform_int_distribution<int> coarse(0, 1);
  std::uniform_real_distribution<double> jitter(-0.002, 0.002);  // no stacked columns
  for (int k = 0; k < kSide; ++k) {
    for (int i = 0; i < kSide; ++i) {
      for (int j = 0; j < kSide; ++j) {
        const double d = coarse(rng) != 0 ? 0.010 : 0.008;
        const Vec3 x((i - 0.5 * (kSide - 1)) * kSpacing + jitter(rng),
                     (j - 0.5 * (kSide - 1)) * kSpacing + jitter(rng),
                     (k + 0.5) * kSpacing + 0.002);
        const std::size_t p = scene.particles.addSphere(x, 0.5 * d, 2650.0);
        scene.particles.velocity[p] = Vec3(0, 0, -1.0);
      }
    }
  }
  if (aspect > 1.0) replaceSpheresByClumps(scene, elongatedClumpShape(aspect), 1.0, 11);
  scene.dt = 2e-5;  // below the critical step of all three beds (3:1 members: 2.4e-5 s)
  Simulation sim(std::move(scene));
  sim.run(static_cast<std::uint64_t>(0.4 / sim.scene().dt));
  return sim;
}

void stepCost(benchmark::State& state, double aspect) {
  Simulation sim = pouredBed(aspect);
  for (auto _ : state) sim.step();
  const double steps = static_cast<double>(state.iterations());
  const double grains = kSide * kSide * kSide;
  const double spheres = static_cast<double>(sim.scene().particles.size());
  state.counters["grain_steps_per_s"] =
      benchmark::Counter(grains * steps, benchmark::Counter::kIsRate);
  state.counters["sphere_steps_per_s"] =
      benchmark::Counter(spheres * steps, benchmark::Counter::kIsRate);
  state.counters["contacts"] = static_cast<double>(sim.pairContacts().touching());
}

}  // namespace

BENCHMARK_CAPTURE(stepCost, spheres, 1.0)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK_CAPTURE(stepCost, clumps_2to1, 2.0)->Unit(benchmark::kMicrosecond)->MinTime(2.0);
BENCHMARK_CAPTURE(stepCost, clumps_3to1, 3.0)->Unit(benchmark::kMicrosecond)->MinTime(2.0);

BENCHMARK_MAIN();
