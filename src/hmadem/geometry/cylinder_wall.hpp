#pragma once
// Analytic cylinder mold: the inner lateral surface of radius R around the local z axis, from
// z = 0 to z = height. One exact surface rather than 32 plates (DESIGN.md "Walls and molds"); the
// faceted mold of chapter 7 of the founding document is makeFacetedCylinder.

#include <algorithm>
#include <cmath>

#include "hmadem/core/types.hpp"
#include "hmadem/geometry/wall_contact.hpp"

namespace hmadem {

struct CylinderWall {
  double radius = 0.0;  // inner radius (m)
  double height = 0.0;  // length along local z from the base at z = 0 (m)

  // Between the ends the normal points to the axis and the overlap is R_s − (R − ρ), also for a
  // centre that has crossed the surface (the mold is solid outside). Beyond an end the closest
  // point is on the rim circle and the normal points from the rim to the centre.
  template <class Emit>
  void contacts(const Vec3& localCentre, double sphereRadius, Emit&& emit) const {
    const double rho = std::hypot(localCentre.x(), localCentre.y());
    // On the axis every direction is as close; +x is an arbitrary but fixed choice.
    const Vec3 radial =
        rho > 0.0 ? Vec3(localCentre.x() / rho, localCentre.y() / rho, 0.0) : Vec3(Vec3::UnitX());
    const double z = std::clamp(localCentre.z(), 0.0, height);
    const Vec3 point(radius * radial.x(), radius * radial.y(), z);
    if (z == localCentre.z()) {
      const double overlap = sphereRadius - (radius - rho);
      if (overlap <= 0.0) return;
      emit(WallContactPoint{-radial, point, overlap, 0});
      return;
    }
    const Vec3 d = localCentre - point;
    const double distance2 = d.squaredNorm();
    if (distance2 >= sphereRadius * sphereRadius) return;
    const double distance = std::sqrt(distance2);
    emit(WallContactPoint{Vec3(d / distance), point, sphereRadius - distance, 0});
  }
};

}  // namespace hmadem
