#pragma once
// Infinite plane: z = 0 of its own frame, solid below, normal +z. The simplest wall, and the
// reference against which plates, boxes and meshes are tested.

#include <cstdint>

#include "hmadem/core/types.hpp"
#include "hmadem/geometry/wall_contact.hpp"

namespace hmadem {

struct PlaneWall {
  // A half-space: a centre below the surface is still in contact (overlap > R), pushed back up.
  template <class Emit>
  void contacts(const Vec3& localCentre, double radius, Emit&& emit) const {
    const double overlap = radius - localCentre.z();
    if (overlap <= 0.0) return;
    emit(WallContactPoint{Vec3::UnitZ(), Vec3(localCentre.x(), localCentre.y(), 0.0), overlap, 0});
  }
};

}  // namespace hmadem
