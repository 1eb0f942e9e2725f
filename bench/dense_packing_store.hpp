#pragma once
// Helpers of bench_dense_cylinder: a file store of the prepared dense packing (the settle of
// 20,000 spheres takes minutes; HMADEM_BENCH_CACHE=<dir> keeps it between runs), and the
// stacked packing of the scale runs (copies of one settled packing stacked in a taller mold, so
// that 80,000 and 320,000 particles need no hours-long settle), and the resident memory.

#include <fmt/core.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "hmadem/engine/simulation.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem::bench {

template <class T>
void writeVector(std::ofstream& out, const std::vector<T>& v) {
  out.write(reinterpret_cast<const char*>(v.data()),
            static_cast<std::streamsize>(v.size() * sizeof(T)));
}

template <class T>
void readVector(std::ifstream& in, std::vector<T>& v, std::size_t n) {
  v.resize(n);
  in.read(reinterpret_cast<char*>(v.data()), static_cast<std::streamsize>(n * sizeof(T)));
}

// Particles (kinematics and sizes), clock and the plate height. Contact history is not stored:
// a loaded packing runs a few hundred steps before it is timed, so its contacts are carried again.
inline void savePacking(const Simulation& sim, const std::string& file) {
  const Scene& s = sim.scene();
  const Particles& p = s.particles;
  std::ofstream out(file, std::ios::binary);
  const std::uint64_t n = p.size();
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  for (const auto* v : {&p.position, &p.velocity, &p.angularVelocity}) writeVector(out, *v);
  for (const auto* v : {&p.radius, &p.mass, &p.inertia}) writeVector(out, *v);
  const double plateZ = s.walls.back().pose.position.z();
  out.write(reinterpret_cast<const char*>(&plateZ), sizeof plateZ);
  out.write(reinterpret_cast<const char*>(&s.time), sizeof s.time);
}

// Loads into a scene built from the same definition (walls, laws, flags); false if no file.
inline bool loadPacking(Simulation& sim, const std::string& file, double plateRadius) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return false;
  Scene& s = sim.scene();
  Particles& p = s.particles;
  std::uint64_t n = 0;
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (n != p.size()) return false;
  for (auto* v : {&p.position, &p.velocity, &p.angularVelocity}) readVector(in, *v, n);
  for (auto* v : {&p.radius, &p.mass, &p.inertia}) readVector(in, *v, n);
  double plateZ = 0.0;
  in.read(reinterpret_cast<char*>(&plateZ), sizeof plateZ);
  in.read(reinterpret_cast<char*>(&s.time), sizeof s.time);
  if (!in) return false;
  s.walls.push_back(makePlate(Vec3(0, 0, plateZ), -Vec3::UnitZ(), plateRadius, plateRadius));
  return true;
}

// `copies` copies of the packing stacked along z in one taller mold, each 0.5 mm above the top of
// the one below (the plate height of the pressed packing), the plate on top of the last. Walls:
// the scene's bottom (0), a mold (1) made taller, the plate (last).
inline Scene stackedPacking(const Scene& base, int copies, double moldRadius) {
  Scene s = base;
  const Particles& b = base.particles;
  const double pitch = base.walls.back().pose.position.z() + 0.5e-3;
  Particles& p = s.particles;
  for (int c = 1; c < copies; ++c) {
    for (std::size_t i = 0; i < b.size(); ++i) {
      p.addSphere(b.position[i] + Vec3(0, 0, c * pitch), b.radius[i], 1.0);
      p.mass.back() = b.mass[i];
      p.inertia.back() = b.inertia[i];
      p.velocity.back() = b.velocity[i];
      p.angularVelocity.back() = b.angularVelocity[i];
    }
  }
  const double top = copies * pitch - 0.5e-3;
  s.walls[1] = makeCylinderMold(moldRadius, top * 1.05, Vec3::Zero(), "mold");
  s.walls.back().pose.position.z() = top;
  return s;
}

// The packing with its particles renumbered: "morton" sorts them along a Z-order curve of their
// centres (cells of the smallest diameter), "shuffled" at random (seed 1), to measure what the
// memory order of the particle arrays is worth. Free spheres only (the bench has no clumps).
inline Scene reorderedPacking(const Scene& base, const std::string& order) {
  const Particles& b = base.particles;
  std::vector<std::size_t> perm(b.size());
  for (std::size_t i = 0; i < perm.size(); ++i) perm[i] = i;
  if (order == "shuffled") {
    std::mt19937_64 rng(1);
    std::shuffle(perm.begin(), perm.end(), rng);
  } else if (order == "morton") {
    Vec3 low = b.position[0];
    double rMin = b.radius[0];
    for (std::size_t i = 0; i < b.size(); ++i) {
      low = low.cwiseMin(b.position[i]);
      rMin = std::min(rMin, b.radius[i]);
    }
    auto spread = [](std::uint64_t v) {  // 21 bits → every third of 63
      v &= 0x1fffff;
      v = (v | v << 32) & 0x1f00000000ffffull;
      v = (v | v << 16) & 0x1f0000ff0000ffull;
      v = (v | v << 8) & 0x100f00f00f00f00full;
      v = (v | v << 4) & 0x10c30c30c30c30c3ull;
      v = (v | v << 2) & 0x1249249249249249ull;
      return v;
    };
    std::vector<std::uint64_t> key(b.size());
    for (std::size_t i = 0; i < b.size(); ++i) {
      const Vec3 c = (b.position[i] - low) / (2.0 * rMin);
      key[i] = spread(static_cast<std::uint64_t>(c.x())) |
               spread(static_cast<std::uint64_t>(c.y())) << 1 |
               spread(static_cast<std::uint64_t>(c.z())) << 2;
    }
    std::stable_sort(perm.begin(), perm.end(),
                     [&](std::size_t a, std::size_t c) { return key[a] < key[c]; });
  }
  Scene s = base;
  Particles& p = s.particles;
  for (std::size_t k = 0; k < perm.size(); ++k) {
    const std::size_t i = perm[k];
    p.position[k] = b.position[i];
    p.velocity[k] = b.velocity[i];
    p.angularVelocity[k] = b.angularVelocity[i];
    p.force[k] = b.force[i];
    p.torque[k] = b.torque[i];
    p.externalForce[k] = b.externalForce[i];
    p.radius[k] = b.radius[i];
    p.mass[k] = b.mass[i];
    p.inertia[k] = b.inertia[i];
    p.body[k] = b.body[i];
    p.flags[k] = b.flags[i];
  }
  return s;
}

// Resident set size of this process (bytes), from /proc/self/status (0 where not available).
inline double residentBytes() {
  std::ifstream status("/proc/self/status");
  std::string key;
  while (status >> key) {
    if (key == "VmRSS:") {
      double kb = 0.0;
      status >> kb;
      return kb * 1024.0;
    }
  }
  return 0.0;
}

}  // namespace hmadem::bench
