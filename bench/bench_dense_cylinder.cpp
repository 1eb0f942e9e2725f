// Benchmark "dense-cylinder" (issue 2): a 150 mm cylinder of N spheres, diameters uniform in
// 4.75–12.5 mm, density 2650 kg/m³, linear contacts (k_n = 2e4 N/m, e = 0.5, μ = 0.5) at
// dt = 2e-5 s, local damping 0.3, settled under gravity, then pushed by a plate to a dense packing
// (10 kPa) and held. Only the dense phase is timed: particle-steps per second (N × steps / wall
// seconds) with 1 and 2 threads. N from HMADEM_BENCH_N (default 5000).
// DenseCylinderBurgers times the same packing with the Burgers law (table 3.1, Superpave mastic at
// 150 °C) for the cost per particle-step against the linear law (issue 3). Its contacts are far
// stiffer (K_m = E1·(R_a+R_b) ≈ 3e5 N/m), so its inertial mass is scaled to keep dt = 2e-5 s
// stable.
//   build/release/bench/bench_dense_cylinder   (bench/run runs it for 5,000 and 20,000)

#include <benchmark/benchmark.h>
#include <fmt/core.h>
#include <omp.h>

#include <cstdlib>
#include <optional>

#include "hmadem/engine/simulation.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/io/scenario_reader.hpp"
#include "hmadem/motion/time_step.hpp"
#include "hmadem/protocol/scenario_setup.hpp"
#include "hmadem/protocol/specimen_state.hpp"

namespace {

using namespace hmadem;

constexpr double kPlatePressure_Pa = 10e3;  // 177 N on the 150 mm plate, as the peer decks

Simulation prepareDensePacking(int n) {
  const std::string scenario = fmt::format(R"(
[scenario]
seed = 2026
[mold]
diameter_mm = 150.0
height_mm = 300.0
[particles]
count = {}
diameter_min_mm = 4.75
diameter_max_mm = 12.5
density_kg_m3 = 2650.0
[contact]
normal_stiffness_N_per_m = 2.0e4
tangential_stiffness_ratio = 0.2857142857
restitution = 0.5
friction = 0.5
[engine]
time_step_s = 2.0e-5
local_damping = 0.3
)",
                                           n);
  io::ScenarioReader reader = io::ScenarioReader::fromString(scenario, "dense-cylinder");
  const protocol::SceneDefinition definition = protocol::readSceneDefinition(reader);
  reader.finish();
  Simulation sim(protocol::buildScene(definition));
  // Settle: fall until the kinetic energy is small (at most 3 s of simulated time).
  const double eRef = n * sim.scene().particles.mass[0] * 9.81 * 0.008;
  while (sim.scene().time < 3.0) {
    sim.run(500);
    if (sim.scene().time > 0.3 && sim.kineticEnergy() < 1e-4 * eRef) break;
  }
  // Push a plate down at 0.25 m/s until it carries 10 kPa, then hold it there.
  const double top = protocol::packingTop(sim.scene().particles, 0.0);
  const double radius = 0.075;
  sim.scene().walls.push_back(makePlate(Vec3(0, 0, top + 0.002), -Vec3::UnitZ(), radius, radius));
  const std::size_t plate = sim.scene().walls.size() - 1;
  const double target = kPlatePressure_Pa * kPi * radius * radius;
  sim.scene().walls[plate].velocity = Vec3(0, 0, -0.25);
  while (sim.scene().walls[plate].force.z() < target && sim.scene().time < 6.0) sim.step();
  sim.scene().walls[plate].velocity.setZero();
  sim.run(2000);
  return sim;
}

const Simulation& densePacking() {
  static std::optional<Simulation> prepared;
  if (!prepared) {
    const char* env = std::getenv("HMADEM_BENCH_N");
    prepared.emplace(prepareDensePacking(env ? std::atoi(env) : 5000));
  }
  return *prepared;
}

void timeSteps(benchmark::State& state, Simulation& sim) {
  const auto n = static_cast<double>(sim.scene().particles.size());
  for (auto _ : state) sim.step();
  state.counters["particle_steps_per_s"] =
      benchmark::Counter(n * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["particles"] = n;
  state.counters["contacts_per_particle"] =
      2.0 * static_cast<double>(sim.pairContacts().touching()) / n;
  const double area = kPi * 0.075 * 0.075;
  const double top = sim.scene().walls.back().pose.position.z();
  state.counters["solid_fraction"] = protocol::solidVolume_m3(sim.scene()) / (area * top);
  state.counters["neighbour_builds"] = static_cast<double>(sim.neighborGrid().builds());
}

void DenseCylinderStep(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Simulation sim = densePacking();
  timeSteps(state, sim);
}

void DenseCylinderBurgers(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Simulation sim = densePacking();
  Scene& scene = sim.scene();
  scene.particleLaw = BurgersLaw(BurgersLawParameters{});
  scene.wallLaw = scene.particleLaw;
  const double unscaled = criticalTimeStep(scene);
  scene.inertialMassScale = std::max(1.0, std::pow(scene.dt / unscaled, 2.0));
  timeSteps(state, sim);
  state.counters["inertial_mass_scale"] = scene.inertialMassScale;
}

BENCHMARK(DenseCylinderStep)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(3000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK(DenseCylinderBurgers)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(3000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
