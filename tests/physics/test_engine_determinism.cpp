// Results depend on the seed alone, not on the thread count: each particle gathers its contact
// forces in a fixed order and no kernel uses atomics. The state after N steps is hashed bit for
// bit with 1 and with 2 threads.

#include <gtest/gtest.h>
#include <omp.h>

#include <cstring>

#include "../support/scene_builders.hpp"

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

std::uint64_t runWithThreads(int threads) {
  omp_set_num_threads(threads);
  Scene scene = testing::emptyScene(2e-6, Vec3(0, 0, -9.81), 0.3);
  scene.particleLaw = testing::linearLaw(1e5, 0.5, 0.5);
  scene.wallLaw = scene.particleLaw;
  testing::addGasOfSpheres(scene, 8, 0.005, 2.05 * 0.005, 0.5, 11);
  Simulation sim(std::move(scene));
  sim.run(3000);
  EXPECT_GT(sim.pairContacts().touching(), 0u);
  return hashState(sim.scene().particles);
}

}  // namespace

TEST(Determinism, SameHashWithOneAndTwoThreads) {
  const std::uint64_t one = runWithThreads(1);
  const std::uint64_t two = runWithThreads(2);
  EXPECT_EQ(one, two);
  EXPECT_EQ(one, runWithThreads(1));  // and run to run
}

}  // namespace hmadem
