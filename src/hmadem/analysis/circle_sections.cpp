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

}  // namespace

double circleDiscOverlapArea(double r, double rho, double d) {
  if (r <= 0.0 || rho <= 0.0 || d >= r + rho) return 0.0;
  if (d <= std::abs(rho - r)) {
    const double smaller = std::min(r, rho);
    return kPi * smaller * smaller;
  }
  // The lens as two circular segments: r²·α + ρ²·β − ½·sqrt(Heron product of d, r, ρ), with α and
  // β the half angles the common chord subtends at each centre.
  const double cosAlpha = std::clamp((d * d + r * r - rho * rho) / (2.0 * d * r), -1.0, 1.0);
  const double cosBeta = std::clamp((d * d + rho * rho - r * r) / (2.0 * d * rho), -1.0, 1.0);
  const double heron = (-d + r + rho) * (d + r - rho) * (d - r + rho) * (d + r + rho);
  return r * r * std::acos(cosAlpha) + rho * rho * std::acos(cosBeta) -
         0.5 * std::sqrt(std::max(heron, 0.0));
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
