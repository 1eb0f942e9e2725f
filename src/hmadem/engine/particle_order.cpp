#include "hmadem/engine/particle_order.hpp"

#include <algorithm>
#include <cstdint>
#include <numeric>
#include <stdexcept>

namespace hmadem {
namespace {

// The low 21 bits of v, spread to every third bit of 63 (bit k goes to bit 3k).
std::uint64_t spreadBits(std::uint64_t v) {
  v &= 0x1fffffull;
  v = (v | v << 32) & 0x1f00000000ffffull;
  v = (v | v << 16) & 0x1f0000ff0000ffull;
  v = (v | v << 8) & 0x100f00f00f00f00full;
  v = (v | v << 4) & 0x10c30c30c30c30c3ull;
  v = (v | v << 2) & 0x1249249249249249ull;
  return v;
}

// The cell coordinate of x on a grid of `cell` from `low`, clamped to the 21 bits of the key.
std::uint64_t cellCoordinate(double x, double low, double cell) {
  const double c = std::clamp((x - low) / cell, 0.0, double((1u << 21) - 1));
  return static_cast<std::uint64_t>(c);
}

template <class T>
void permute(std::vector<T>& a, const std::vector<std::size_t>& order) {
  std::vector<T> moved(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) moved[k] = a[order[k]];
  a.swap(moved);
}

}  // namespace

std::vector<std::size_t> zOrder(const Particles& particles) {
  const std::size_t n = particles.size();
  std::vector<std::size_t> order(n);
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (n == 0) return order;
  Vec3 low = particles.position[0];
  double rMin = particles.radius[0];
  for (std::size_t i = 0; i < n; ++i) {
    low = low.cwiseMin(particles.position[i]);
    rMin = std::min(rMin, particles.radius[i]);
  }
  const double cell = rMin > 0.0 ? 2.0 * rMin : 1.0;
  std::vector<std::uint64_t> key(n);
  for (std::size_t i = 0; i < n; ++i) {
    const Vec3& x = particles.position[i];
    key[i] = spreadBits(cellCoordinate(x.x(), low.x(), cell)) |
             spreadBits(cellCoordinate(x.y(), low.y(), cell)) << 1 |
             spreadBits(cellCoordinate(x.z(), low.z(), cell)) << 2;
  }
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return key[a] < key[b]; });
  return order;
}

void renumberParticles(Scene& scene, const std::vector<std::size_t>& order) {
  Particles& particles = scene.particles;
  const std::size_t n = particles.size();
  std::vector<std::uint32_t> newIndex(n, UINT32_MAX);
  if (order.size() != n) throw std::invalid_argument("renumberParticles: not a permutation");
  for (std::size_t k = 0; k < n; ++k) {
    if (order[k] >= n || newIndex[order[k]] != UINT32_MAX)
      throw std::invalid_argument("renumberParticles: not a permutation");
    newIndex[order[k]] = static_cast<std::uint32_t>(k);
  }
  particles.forEachArray([&](auto& a) { permute(a, order); });
  for (std::uint32_t& m : scene.bodies.member) m = newIndex[m];
}

}  // namespace hmadem
