#pragma once
// Finite rectangular plate: |x| ≤ halfLengthX, |y| ≤ halfWidthY in z = 0 of its own frame,
// front normal +z. Platens, the kneading plate row and the faces of boxes are plates. A plate is
// convex, so a sphere touches it at most once: the feature is always 0, and a sphere rolling over
// an edge keeps its contact history.

#include "hmadem/core/types.hpp"
#include "hmadem/geometry/rectangle_contact.hpp"
#include "hmadem/geometry/wall_contact.hpp"

namespace hmadem {

struct PlateWall {
  double halfLengthX = 0.0;  // half extent along local x (m)
  double halfWidthY = 0.0;   // half extent along local y (m)
  bool twoSided = false;     // false: only the +z side pushes (see rectangleContact)

  template <class Emit>
  void contacts(const Vec3& localCentre, double radius, Emit&& emit) const {
    WallContactPoint c;
    if (rectangleContact(localCentre, radius, halfLengthX, halfWidthY, twoSided, c)) {
      c.feature = 0;
      emit(c);
    }
  }
};

}  // namespace hmadem
