#pragma once
// Open-top box mold (the tetragonal mold of chapter 7 and the APA box of chapter 6 of the
// founding document): the inner surfaces of a box with its bottom centred on the local origin.
// Bottom z = 0 is feature 0; the sides x = −L/2, x = +L/2, y = −W/2, y = +W/2 are features 1–4,
// each a one-sided rectangle facing inward from z = 0 to z = height. A sphere in an edge or a
// corner of the box touches two or three faces and gets one contact from each.

#include <cstdint>

#include "hmadem/core/types.hpp"
#include "hmadem/geometry/rectangle_contact.hpp"
#include "hmadem/geometry/wall_contact.hpp"

namespace hmadem {

struct BoxWall {
  double lengthX = 0.0;  // inner length along local x (m)
  double widthY = 0.0;   // inner width along local y (m)
  double height = 0.0;   // side height above the bottom (m)

  template <class Emit>
  void contacts(const Vec3& c, double radius, Emit&& emit) const {
    const double hx = 0.5 * lengthX, hy = 0.5 * widthY, hz = 0.5 * height;
    WallContactPoint p;
    // Each face in its own (u, v, w) frame, w along the inward normal; answers mapped back.
    if (rectangleContact(c, radius, hx, hy, false, p)) {
      p.feature = 0;
      emit(p);
    }
    // x = −L/2, inward +x: (u, v, w) = (y, z − H/2, x + L/2).
    if (rectangleContact(Vec3(c.y(), c.z() - hz, c.x() + hx), radius, hy, hz, false, p)) {
      emit(WallContactPoint{Vec3(p.normal.z(), p.normal.x(), p.normal.y()),
                            Vec3(-hx, p.point.x(), p.point.y() + hz), p.overlap, 1});
    }
    // x = +L/2, inward −x: (u, v, w) = (y, z − H/2, L/2 − x).
    if (rectangleContact(Vec3(c.y(), c.z() - hz, hx - c.x()), radius, hy, hz, false, p)) {
      emit(WallContactPoint{Vec3(-p.normal.z(), p.normal.x(), p.normal.y()),
                            Vec3(hx, p.point.x(), p.point.y() + hz), p.overlap, 2});
    }
    // y = −W/2, inward +y: (u, v, w) = (x, z − H/2, y + W/2).
    if (rectangleContact(Vec3(c.x(), c.z() - hz, c.y() + hy), radius, hx, hz, false, p)) {
      emit(WallContactPoint{Vec3(p.normal.x(), p.normal.z(), p.normal.y()),
                            Vec3(p.point.x(), -hy, p.point.y() + hz), p.overlap, 3});
    }
    // y = +W/2, inward −y: (u, v, w) = (x, z − H/2, W/2 − y).
    if (rectangleContact(Vec3(c.x(), c.z() - hz, hy - c.y()), radius, hx, hz, false, p)) {
      emit(WallContactPoint{Vec3(p.normal.x(), -p.normal.z(), p.normal.y()),
                            Vec3(p.point.x(), hy, p.point.y() + hz), p.overlap, 4});
    }
  }
};

}  // namespace hmadem
