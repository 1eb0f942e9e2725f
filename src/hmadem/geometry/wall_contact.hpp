#pragma once
// What a wall answers about a sphere (STYLE.md habit 3: a wall answers geometry, a driver moves
// it, a law pushes on it). All quantities in world coordinates and SI units.

#include <cstdint>

#include "hmadem/core/types.hpp"

namespace hmadem {

struct WallContactPoint {
  Vec3 normal;                // unit vector from the wall surface toward the sphere centre
  Vec3 point;                 // closest point on the wall surface
  double overlap = 0.0;       // radius − distance from centre to surface; > 0 means touching
  std::uint32_t feature = 0;  // which face/triangle/part of the wall, stable between steps
};

}  // namespace hmadem
