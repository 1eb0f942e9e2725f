// Results depend on the seed alone, not on the thread count: each particle gathers its contact
// forces in a fixed order and no kernel uses atomics. The state after N steps is hashed bit for
// bit with 1 and with 2 threads. One thread sums the pair forces inside the pair kernel
// (PairSums::kDirect), two through the gather: the tests below compare the two ways, walls
// included.

#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "../support/scene_builders.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

std::uint64_t hashState(const Particles& p) {
  std::uint64_t h = 1469598103934665603ull;  // FNV-1a over the bytes of positions and velocities
  auto mix = [&](const Vec3& v) {
    unsigned char bytes[sizeof(double) * 3];
    std::memcpy(bytes, v.data(), sizeof(bytes));
    for (unsigned char b : bytes) h = (h ^ b) * 1099511628211ull;
  };
  for (std::size_t i = 0; i < p.size(); ++i) {
    mix(p.position[i]);
    mix(p.velocity[i]);
    mix(p.angularVelocity[i]);
  }
  return h;
}

// perSide³ spheres; above 12³ (kParallelThreshold) the kernels run in parallel. The thread
// governor is off unless asked for, so that two threads are really two.
std::uint64_t runWithThreads(int threads, int perSide = 8, int steps = 3000, bool governor = false,
                             bool floor = false) {
  omp_set_num_threads(threads);
  Scene scene = testing::emptyScene(2e-6, Vec3(0, 0, -9.81), 0.3);
  scene.particleLaw = testing::linearLaw(1e5, 0.5, 0.5);
  scene.wallLaw = scene.particleLaw;
  testing::addGasOfSpheres(scene, perSide, 0.005, 2.05 * 0.005, 0.5, 11);
  if (floor) scene.walls.push_back(makePlane(Vec3::Zero(), Vec3::UnitZ(), "floor"));
  Simulation sim(std::move(scene));
  sim.threadGovernor().setEnabled(governor);
  sim.run(static_cast<std::uint64_t>(steps));
  EXPECT_GT(sim.pairContacts().touching(), 0u);
  if (floor) {
    EXPECT_GT(sim.wallContacts().size(), 0u);
  }
  EXPECT_GT(sim.neighborGrid().builds(), 1u);
  EXPECT_EQ(omp_get_max_threads(), threads);  // the caller's count, also after a governed step
  return hashState(sim.scene().particles);
}

}  // namespace

TEST(Determinism, SameHashWithOneAndTwoThreads) {
  const std::uint64_t one = runWithThreads(1);
  const std::uint64_t two = runWithThreads(2);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, runWithThreads(1));  // and run to run
}

// 4,096 spheres: every kernel runs in its parallel branch.
TEST(Determinism, SameHashWithOneAndTwoThreadsInTheParallelKernels) {
  const std::uint64_t one = runWithThreads(1, 16, 1500);
  EXPECT_EQ(one, runWithThreads(2, 16, 1500));
  // The governor switches between one and two threads from step to step: the same state.
  EXPECT_EQ(one, runWithThreads(2, 16, 1500, true));
}

// The bottom layer lands on a floor: the wall forces come after the pair sums in both ways.
TEST(Determinism, SameHashWithOneAndTwoThreadsOnAFloor) {
  EXPECT_EQ(runWithThreads(1, 16, 1500, false, true), runWithThreads(2, 16, 1500, false, true));
}

}  // namespace hmadem
