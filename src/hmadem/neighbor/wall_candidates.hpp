#pragma once
// Broad phase of particle–wall contact: every (particle, wall) whose sphere, inflated by the
// reach (the Verlet skin plus any film), touches the wall. Found when the Verlet list is rebuilt;
// contact/wall_contacts.hpp keeps the contact table built on them.

#include <cstdint>
#include <vector>

#include "hmadem/core/particles.hpp"
#include "hmadem/geometry/wall.hpp"

namespace hmadem {

struct WallCandidate {
  std::uint32_t particle;
  std::uint32_t wall;
  friend bool operator<(const WallCandidate& a, const WallCandidate& b) {
    return a.particle != b.particle ? a.particle < b.particle : a.wall < b.wall;
  }
  friend bool operator==(const WallCandidate& a, const WallCandidate& b) = default;
};

// Candidates of particle–wall contact: every (particle, wall) closer than the skin, in
// (particle, wall) order.
std::vector<WallCandidate> findWallCandidates(const Particles& particles,
                                              const std::vector<Wall>& walls, double skin);

}  // namespace hmadem
