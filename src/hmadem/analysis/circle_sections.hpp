#pragma once
// Areas of a horizontal section of a sphere (a circle) that lie inside a horizontal section of
// the specimen: a concentric disc of the mold (rings) or a rectangle (beam molds, nested
// rectangles). Both are closed forms; the sphere volumes integrate them over z.

namespace hmadem::analysis {

// An axis-aligned rectangle in the horizontal plane.
struct Rectangle {
  double x_min = 0.0;
  double x_max = 0.0;
  double y_min = 0.0;
  double y_max = 0.0;
};

// Area common to a circle of radius `r` and a circle of radius `rho` whose centres are `d` apart
// (the lens of two intersecting circles; the smaller circle's area when one contains the other).
double circleDiscOverlapArea(double r, double rho, double d);

// Area common to the circle of radius `r` centred at (cx, cy) and `rect`, by inclusion–exclusion of
// four quadrant areas, each a closed form in the primitive of sqrt(r² − x²).
double circleRectangleOverlapArea(double cx, double cy, double r, const Rectangle& rect);

}  // namespace hmadem::analysis
