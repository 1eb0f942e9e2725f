#include "hmadem/analysis/circle_sections.hpp"

#include <algorithm>
#include <cmath>

#include "hmadem/core/types.hpp"

namespace hmadem::analysis {
namespace {

// Primitive of sqrt(r² − x²): (x·sqrt(r² − x²) + r²·asin(x/r)) / 2, with x clamped to [−r, r].
double chordPrimitive(double x, double r) {
  const double xc = std::clamp(x, -r, r);
  return 0.5 * (xc * std::sqrt(std::max(r * r - xc * xc, 0.0)) + r * r * std::asin(xc / r));
}

// Area of the disc of radius r centred at the origin with X ≤ x and Y ≤ y. Integrated column by
// column: the column at X spans −s(X)..min(y, s(X)) with s = sqrt(r² − X²).
double quadrantArea(double x, double y, double r) {
  if (x <= -r || y <= -r) return 0.0;
  const double xe = std::min(x, r);
  if (y >= r) return 2.0 * (chordPrimitive(xe, r) - chordPrimitive(-r, r));
  // Columns with |X| < w reach above y and are cut at y; outer columns lie wholly below y when
  // y > 0 and wholly above it (empty) when y < 0.
  const double w = std::sqrt(std::max(r * r - y * y, 0.0));
  double area = 0.0;
  const double middleEnd = std::min(xe, w);
  if (middleEnd > -w) {
    area += y * (middleEnd + w) + chordPrimitive(middleEnd, r) - chordPrimitive(-w, r);
  }
  if (y > 0.0) {
    const double leftEnd = std::min(xe, -w);
    area += 2.0 * (chordPrimitive(leftEnd, r) - chordPrimitive(-r, r));
    if (xe > w) area += 2.0 * (chordPrimitive(xe, r) - chordPrimitive(w, r));
  }
  return area;
}

// Area of the segment of a circle of radius `radius` cut off by a chord that subtends 2·φ at the
// centre: R²·(θ − sin θ)/2 with θ = 2φ; a series for small θ, where θ − sin θ cancels.
double segmentArea(double radius, double halfAngle) {
  const double theta = 2.0 * halfAngle;
  double thetaMinusSin = 0.0;
  if (theta < 0.25) {
    // θ³/3! − θ⁵/5! + θ⁷/7! − θ⁹/9! + θ¹¹/11!; the next term is below 1e-15 of the sum.
    const double t2 = theta * theta;
    thetaMinusSin =
        theta * t2 *
        (1.0 / 6.0 -
         t2 * (1.0 / 120.0 - t2 * (1.0 / 5040.0 - t2 * (1.0 / 362880.0 - t2 / 39916800.0))));
  } else {
    thetaMinusSin = theta - std::sin(theta);
  }
  return 0.5 * radius * radius * thetaMinusSin;
}

}  // namespace

double circleDiscOverlapArea(double r, double rho, double d) {
  if (r <= 0.0 || rho <= 0.0 || d >= r + rho) return 0.0;
  if (d <= std::abs(rho - r)) {
    const double smaller = std::min(r, rho);
    return kPi * smaller * smaller;
  }
  // The lens is two circular segments cut off by the common chord. Its half-length h comes from
  // the Heron product of the triangle (d, r, ρ), whose factors keep their accuracy when the lens
  // is a sliver; each segment from its half angle. The textbook form
  // r²·acos(·) + ρ²·acos(·) − ½·sqrt(Heron) cancels large terms for a thin lens of a large ring,
  // and that noise stalls the adaptive quadrature.
  const double heron = (-d + r + rho) * (d + r - rho) * (d - r + rho) * (d + r + rho);
  const double h = 0.5 * std::sqrt(std::max(heron, 0.0)) / d;
  const double toChordFromR = (d * d + r * r - rho * rho) / (2.0 * d);
  const double toChordFromRho = d - toChordFromR;
  return segmentArea(r, std::atan2(h, toChordFromR)) +
         segmentArea(rho, std::atan2(h, toChordFromRho));
}

double circleRectangleOverlapArea(double cx, double cy, double r, const Rectangle& rect) {
  if (r <= 0.0 || rect.x_max <= rect.x_min || rect.y_max <= rect.y_min) return 0.0;
  const double x0 = rect.x_min - cx;
  const double x1 = rect.x_max - cx;
  const double y0 = rect.y_min - cy;
  const double y1 = rect.y_max - cy;
  if (x0 >= r || x1 <= -r || y0 >= r || y1 <= -r) return 0.0;
  if (x0 <= -r && x1 >= r && y0 <= -r && y1 >= r) return kPi * r * r;
  const double area = quadrantArea(x1, y1, r) - quadrantArea(x0, y1, r) - quadrantArea(x1, y0, r) +
                      quadrantArea(x0, y0, r);
  return std::clamp(area, 0.0, kPi * r * r);
}

}  // namespace hmadem::analysis
