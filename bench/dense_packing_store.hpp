#pragma once
// Helpers of bench_dense_cylinder: a file store of the prepared dense packing (the settle of
// 20,000 spheres takes minutes; HMADEM_BENCH_CACHE=<dir> keeps it between runs), and the
// stacked packing of the scale runs (copies of one settled packing stacked in a taller mold, so
// that 80,000 and 320,000 particles need no hours-long settle), and the heap memory a simulation
// holds.

#include <fmt/core.h>
#include <malloc.h>

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <numeric>
#include <random>
#include <string>
#include <vector>

#include "hmadem/engine/particle_order.hpp"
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

// The packing with its particles renumbered, to measure what the memory order of the particle
// arrays is worth: "morton" along a Z-order curve of their present centres (engine/
// particle_order.hpp; buildScene already numbers the generated specimen so, before it settles),
// "shuffled" at random (seed 1). Free spheres only (the bench has no clumps).
inline Scene reorderedPacking(const Scene& base, const std::string& order) {
  Scene s = base;
  std::vector<std::size_t> perm(s.particles.size());
  if (order == "shuffled") {
    std::iota(perm.begin(), perm.end(), std::size_t{0});
    std::mt19937_64 rng(1);
    std::shuffle(perm.begin(), perm.end(), rng);
  } else {
    perm = zOrder(s.particles);
  }
  renumberParticles(s, perm);
  return s;
}

// Heap bytes this process holds in use (glibc's mallinfo2: small blocks and mmap-ed ones). Unlike
// the resident set, it falls when memory is freed, so a difference taken around one object is
// what that object holds, whatever freed pages the allocator reuses.
inline double heapBytesInUse() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks + info.hblkhd);
}

}  // namespace hmadem::bench
