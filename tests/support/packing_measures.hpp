#pragma once
// Measures of a settled packing in a cylindrical mold that the settle tests share.

#include <algorithm>

#include "hmadem/analysis/sphere_volumes.hpp"
#include "hmadem/core/particles.hpp"
#include "hmadem/core/types.hpp"

namespace hmadem::testing {

// Height of the highest particle's top (m).
inline double packingTop(const Particles& p) {
  double top = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) top = std::max(top, p.position[i].z() + p.radius[i]);
  return top;
}

// Solid fraction inside the coaxial cylinder of radius rho between zLo and zHi, from the exact
// sphere–cylinder-slab volumes (a bulk measure away from the walls and the free top).
inline double cylinderSolidFraction(const Particles& p, double rho, double zLo, double zHi) {
  double solid = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    solid += analysis::sphereCylinderSlabVolume(p.position[i], p.radius[i], rho, zLo, zHi);
  }
  return solid / (kPi * rho * rho * (zHi - zLo));
}

}  // namespace hmadem::testing
