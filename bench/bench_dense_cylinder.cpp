// Benchmark "dense-cylinder" (issue 2): a 150 mm cylinder of N spheres, diameters uniform in
// 4.75–12.5 mm, density 2650 kg/m³, linear contacts (k_n = 2e4 N/m, e = 0.5, μ = 0.5) at
// dt = 2e-5 s, local damping 0.3, settled under gravity, then pushed by a plate to a dense packing
// (10 kPa) and held. Only the dense phase is timed: particle-steps per second (N × steps / wall
// seconds) with 1 and 2 threads. N from HMADEM_BENCH_N (default 5000). HMADEM_BENCH_STACK=k
// stacks k copies of that packing in one taller mold (the scale runs: 80,000 and 320,000
// particles without an hours-long settle); HMADEM_BENCH_CACHE=<dir> keeps the prepared packing
// in a file there between runs.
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

#include "dense_packing_store.hpp"
#include "hmadem/engine/simulation.hpp"
#include "hmadem/geometry/wall_factory.hpp"
#include "hmadem/io/scenario_reader.hpp"
#include "hmadem/motion/time_step.hpp"
#include "hmadem/protocol/specimen_state.hpp"
#include "hmadem/specimen/scenario_setup.hpp"

namespace {

using namespace hmadem;

constexpr double kPlatePressure_Pa = 10e3;  // 177 N on the 150 mm plate, as the peer decks

Simulation prepareDensePacking(int n, const std::string& cacheFile) {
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
  const specimen::SceneDefinition definition = specimen::readSceneDefinition(reader);
  reader.finish();
  Simulation sim(specimen::buildScene(definition));
  const double radius = 0.075;
  if (!cacheFile.empty() && bench::loadPacking(sim, cacheFile, radius)) {
    sim.run(500);  // the contacts' history, which the file does not keep
    return sim;
  }
  // Settle: fall until the kinetic energy is small (at most 3 s of simulated time).
  const double eRef = n * sim.scene().particles.mass[0] * 9.81 * 0.008;
  while (sim.scene().time < 3.0) {
    sim.run(500);
    if (sim.scene().time > 0.3 && sim.kineticEnergy() < 1e-4 * eRef) break;
  }
  // Push a plate down at 0.25 m/s until it carries 10 kPa, then hold it there.
  const double top = protocol::packingTop(sim.scene().particles, 0.0);
  sim.scene().walls.push_back(makePlate(Vec3(0, 0, top + 0.002), -Vec3::UnitZ(), radius, radius));
  const std::size_t plate = sim.scene().walls.size() - 1;
  const double target = kPlatePressure_Pa * kPi * radius * radius;
  sim.scene().walls[plate].velocity = Vec3(0, 0, -0.25);
  while (sim.scene().walls[plate].force.z() < target && sim.scene().time < 6.0) sim.step();
  sim.scene().walls[plate].velocity.setZero();
  sim.run(2000);
  if (!cacheFile.empty()) bench::savePacking(sim, cacheFile);
  return sim;
}

const Simulation& densePacking() {
  static std::optional<Simulation> prepared;
  if (!prepared) {
    const char* env = std::getenv("HMADEM_BENCH_N");
    const char* cache = std::getenv("HMADEM_BENCH_CACHE");
    const char* stack = std::getenv("HMADEM_BENCH_STACK");
    const int n = env ? std::atoi(env) : 5000;
    const std::string file =
        cache ? fmt::format("{}/dense-cylinder-{}.bin", cache, n) : std::string();
    prepared.emplace(prepareDensePacking(n, file));
    const int copies = stack ? std::atoi(stack) : 1;
    if (copies > 1) {
      prepared.emplace(bench::stackedPacking(prepared->scene(), copies, 0.075));
      prepared->run(500);  // the copies settle onto each other and carry their contacts
    }
    // HMADEM_BENCH_ORDER=morton|shuffled renumbers the particles (the memory-order lever).
    if (const char* order = std::getenv("HMADEM_BENCH_ORDER")) {
      prepared.emplace(bench::reorderedPacking(prepared->scene(), order));
      prepared->run(500);
    }
  }
  return *prepared;
}

void timeSteps(benchmark::State& state, Simulation& sim) {
  const auto n = static_cast<double>(sim.scene().particles.size());
  // HMADEM_BENCH_FIXED_THREADS=1: always the benchmark's thread count (no fallback to one thread).
  if (std::getenv("HMADEM_BENCH_FIXED_THREADS") != nullptr) sim.threadGovernor().setEnabled(false);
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
  state.counters["one_thread_steps"] = static_cast<double>(sim.threadGovernor().reducedSteps());
}

// The heap memory one simulation of the packing holds once it has stepped (its copy made here,
// with the buffers its neighbour builds grew), per particle.
void timeStepsCountingBytes(benchmark::State& state) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  densePacking();  // the packing prepared once, outside the count
  const double before = bench::heapBytesInUse();
  Simulation sim = densePacking();
  timeSteps(state, sim);
  const double bytes = bench::heapBytesInUse() - before;
  state.counters["bytes_per_particle"] = bytes / static_cast<double>(sim.scene().particles.size());
}

void DenseCylinderStep(benchmark::State& state) {
  timeStepsCountingBytes(state);
}

// The inertial mass scale that keeps the packing's fixed dt stable under the scene's laws (as
// density scaling does for a viscous law's stiff contacts).
void scaleInertiaForTheStep(Scene& scene) {
  const double unscaled = criticalTimeStep(scene.particles, {scene.particleLaw, &scene.wallLaw},
                                           scene.inertialMassScale);
  scene.inertialMassScale = std::max(1.0, std::pow(scene.dt / unscaled, 2.0));
}

// The dense packing stepped with `law` on pairs and walls, its inertia scaled for the step.
void timeStepsWithLaw(benchmark::State& state, const ContactModel& law) {
  omp_set_num_threads(static_cast<int>(state.range(0)));
  Simulation sim = densePacking();
  Scene& scene = sim.scene();
  scene.particleLaw = law;
  scene.wallLaw = law;
  scaleInertiaForTheStep(scene);
  timeSteps(state, sim);
  state.counters["inertial_mass_scale"] = scene.inertialMassScale;
}

void DenseCylinderBurgers(benchmark::State& state) {
  timeStepsWithLaw(state, BurgersLaw(BurgersLawParameters{}));
}

BENCHMARK(DenseCylinderStep)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(3000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

}  // namespace

// The same packing with the mastic film (CoatedStoneLaw, issue 13): the Burgers mastic of
// DenseCylinderBurgers as 12 µm of film on each stone (2 µm left when the stones bear), the
// default 1 GPa stone core; its inertial mass scaled, as for Burgers, to keep dt = 2e-5 s stable.
void DenseCylinderCoated(benchmark::State& state) {
  timeStepsWithLaw(state, CoatedStoneLaw(BurgersLawParameters{}, MasticFilmParameters{12e-6, 2e-6},
                                         StoneCoreParameters{}));
}

BENCHMARK(DenseCylinderCoated)
    ->Arg(1)
    ->Iterations(3000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The same film compacted by slip with its fall-off (slip_compaction 0.03, decay 0.1, session 6):
// what the exploration's extra path (a norm and an exponential per contact) costs.
void DenseCylinderCoatedSlip(benchmark::State& state) {
  MasticFilmParameters film{12e-6, 2e-6};
  film.slipCompaction = 0.03;
  film.slipCompactionDecay = 0.1;
  timeStepsWithLaw(state, CoatedStoneLaw(BurgersLawParameters{}, film, StoneCoreParameters{}));
}

BENCHMARK(DenseCylinderCoatedSlip)
    ->Arg(1)
    ->Iterations(3000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

// The scale runs (HMADEM_BENCH_STACK = 4, 16, 64 copies of the 5,000-sphere packing): fewer
// steps, so that 320,000 particles take minutes.
void DenseCylinderScale(benchmark::State& state) {
  timeStepsCountingBytes(state);
}

BENCHMARK(DenseCylinderScale)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(300)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK(DenseCylinderBurgers)
    ->Arg(1)
    ->Arg(2)
    ->Iterations(3000)
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
