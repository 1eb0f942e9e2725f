#pragma once
// Cundall's local non-viscous damping, applied per component as PFC and YADE do:
// F_d = F − α |F| sign(v). Shared by the sphere and the clump integrators.

#include <cmath>

#include "hmadem/core/types.hpp"

namespace hmadem {

inline Vec3 dampedLocally(const Vec3& force, const Vec3& velocity, double alpha) {
  Vec3 out;
  for (int a = 0; a < 3; ++a) {
    const double sign = velocity[a] > 0.0 ? 1.0 : (velocity[a] < 0.0 ? -1.0 : 0.0);
    out[a] = force[a] - alpha * std::abs(force[a]) * sign;
  }
  return out;
}

}  // namespace hmadem
