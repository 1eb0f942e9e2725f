#pragma once
// Sphere against a finite rectangle: the narrow phase shared by PlateWall and the five faces of
// BoxWall. The rectangle is |u| ≤ halfU, |v| ≤ halfV in the plane w = 0 of its own frame, with
// its front normal +w. The closest point is the rectangle point nearest the centre, so a sphere
// beyond an edge or a corner feels a rim contact whose normal points from the rim to the centre.

#include <algorithm>
#include <cmath>

#include "hmadem/core/types.hpp"
#include "hmadem/geometry/wall_contact.hpp"

namespace hmadem {

// A one-sided rectangle answers only spheres whose centre is in front (w ≥ 0), plus those whose
// centre has sunk less than one radius behind it inside the footprint (overlap up to 2R), so a
// sphere that a fast platen has pushed past the surface is pushed back rather than lost. A
// two-sided rectangle answers both sides with the normal toward the centre.
// `c` is in the rectangle's frame; the answer is too. Returns true when touching (overlap > 0).
inline bool rectangleContact(const Vec3& c, double radius, double halfU, double halfV,
                             bool twoSided, WallContactPoint& out) {
  const double w = c.z();
  if (w >= radius || w <= -radius) return false;
  const double u = std::clamp(c.x(), -halfU, halfU);
  const double v = std::clamp(c.y(), -halfV, halfV);
  const bool overFace = (u == c.x()) && (v == c.y());
  if (w < 0.0 && !twoSided) {
    if (!overFace) return false;  // behind the rim of a one-sided plate: nothing to touch
    out.normal = Vec3::UnitZ();
    out.point = Vec3(u, v, 0.0);
    out.overlap = radius - w;
    return true;
  }
  const Vec3 point(u, v, 0.0);
  const Vec3 d = c - point;
  const double distance2 = d.squaredNorm();
  if (distance2 >= radius * radius) return false;
  const double distance = std::sqrt(distance2);
  // Centre exactly on the surface: the face normal is the only sensible direction.
  out.normal = distance > 0.0 ? Vec3(d / distance) : Vec3::UnitZ();
  out.point = point;
  out.overlap = radius - distance;
  return true;
}

}  // namespace hmadem
