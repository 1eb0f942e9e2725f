#include "hmadem/analysis/sphere_volumes.hpp"

#include <algorithm>
#include <array>
#include <boost/math/quadrature/gauss_kronrod.hpp>
#include <cmath>
#include <vector>

namespace hmadem::analysis {
namespace {

// Radius of the horizontal section of the sphere at height offset u = z − zc.
double sectionRadius(double radius, double u) {
  return std::sqrt(std::max(radius * radius - u * u, 0.0));
}

// Integrates `sectionArea(z)` over [z_lo, z_hi], split at the heights where the section circle of
// radius sqrt(R² − (z − zc)²) has one of the radii in `kinkRadii` (where the area stops being
// smooth). Each piece is integrated by adaptive Gauss–Kronrod.
template <class SectionArea, std::size_t N>
double integrateSections(SectionArea sectionArea, double zc, double radius,
                         const std::array<double, N>& kinkRadii, double z_lo, double z_hi,
                         const QuadratureOptions& options, double* error_estimate) {
  std::vector<double> cuts{z_lo, z_hi};
  for (const double s : kinkRadii) {
    if (s <= 0.0 || s >= radius) continue;
    const double u = std::sqrt(radius * radius - s * s);
    for (const double z : {zc - u, zc + u}) {
      if (z > z_lo && z < z_hi) cuts.push_back(z);
    }
  }
  std::sort(cuts.begin(), cuts.end());
  double volume = 0.0;
  double error = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    if (cuts[i + 1] <= cuts[i]) continue;
    // At a cut the area behaves like a half-integer power of the distance to it (the section
    // radius has a square-root at a pole; a lens deviates as δ^{3/2} from tangency). The smoothstep
    // z = a + (b − a)(3s² − 2s³) makes z − a ∝ s² at both ends, so the integrand in s is smooth
    // there and Gauss–Kronrod converges at its full rate instead of bisecting toward the ends.
    const double a = cuts[i];
    const double width = cuts[i + 1] - cuts[i];
    // Boost's tolerance is relative to the integral; adding the constant πR²·width (integrated
    // exactly by every rule, so the error estimate is unchanged) makes it relative to the
    // sphere's scale instead. Otherwise a sphere barely touching a boundary would ask for a tiny
    // sliver to 1e-10 of itself, below the rounding of its section area.
    const double offset = kPi * radius * radius * width;
    const auto smoothed = [&](double t) {
      return sectionArea(a + width * t * t * (3.0 - 2.0 * t)) * 6.0 * width * t * (1.0 - t) +
             offset;
    };
    double pieceError = 0.0;
    volume += boost::math::quadrature::gauss_kronrod<double, 15>::integrate(
                  smoothed, 0.0, 1.0, options.max_depth, options.relative_tolerance, &pieceError) -
              offset;
    error += pieceError;
  }
  if (error_estimate) *error_estimate = error;
  return volume;
}

// π·∫₀ᵘ min(R² − t², ρ²) dt: the section of a sphere centred on the axis is the smaller of its own
// circle and the cylinder's. Odd in u.
double coaxialPrimitive(double u, double radius, double rho) {
  const double a = std::abs(u);
  const double uStar = sectionRadius(radius, rho);  // |u| below which the section exceeds ρ
  double value = 0.0;
  if (a <= uStar) {
    value = rho * rho * a;
  } else {
    value = rho * rho * uStar + radius * radius * (a - uStar) -
            (a * a * a - uStar * uStar * uStar) / 3.0;
  }
  return std::copysign(kPi * value, u);
}

}  // namespace

double sphereVolume(double radius) {
  return 4.0 / 3.0 * kPi * radius * radius * radius;
}

double sphereVolumeBelow(double zc, double radius, double z) {
  if (z >= zc + radius) return sphereVolume(radius);  // a whole sphere counts exactly
  const double h = std::clamp(z - (zc - radius), 0.0, 2.0 * radius);
  return kPi * h * h * (3.0 * radius - h) / 3.0;
}

double sphereSlabVolume(double zc, double radius, double z_lo, double z_hi) {
  if (z_hi <= z_lo) return 0.0;
  return std::max(sphereVolumeBelow(zc, radius, z_hi) - sphereVolumeBelow(zc, radius, z_lo), 0.0);
}

double sphereCylinderSlabVolume(const Vec3& centre, double radius, double rho, double z_lo,
                                double z_hi, const QuadratureOptions& options,
                                double* error_estimate) {
  if (error_estimate) *error_estimate = 0.0;
  const double zc = centre.z();
  const double lo = std::max(z_lo, zc - radius);
  const double hi = std::min(z_hi, zc + radius);
  if (hi <= lo || rho <= 0.0 || radius <= 0.0) return 0.0;
  const double d = std::hypot(centre.x(), centre.y());
  if (d + radius <= rho) return sphereSlabVolume(zc, radius, lo, hi);
  if (d - radius >= rho) return 0.0;
  if (d == 0.0)
    return coaxialPrimitive(hi - zc, radius, rho) - coaxialPrimitive(lo - zc, radius, rho);
  const auto area = [&](double z) {
    return circleDiscOverlapArea(sectionRadius(radius, z - zc), rho, d);
  };
  // The lens changes form where the section circle touches the cylinder from inside or outside.
  const std::array<double, 2> kinks{std::abs(rho - d), rho + d};
  return integrateSections(area, zc, radius, kinks, lo, hi, options, error_estimate);
}

double sphereBoxVolume(const Vec3& centre, double radius, const Rectangle& section, double z_lo,
                       double z_hi, const QuadratureOptions& options, double* error_estimate) {
  if (error_estimate) *error_estimate = 0.0;
  const double zc = centre.z();
  const double lo = std::max(z_lo, zc - radius);
  const double hi = std::min(z_hi, zc + radius);
  if (hi <= lo || radius <= 0.0) return 0.0;
  const double cx = centre.x();
  const double cy = centre.y();
  if (cx + radius <= section.x_min || cx - radius >= section.x_max ||
      cy + radius <= section.y_min || cy - radius >= section.y_max) {
    return 0.0;
  }
  if (cx - radius >= section.x_min && cx + radius <= section.x_max &&
      cy - radius >= section.y_min && cy + radius <= section.y_max) {
    return sphereSlabVolume(zc, radius, lo, hi);
  }
  const auto area = [&](double z) {
    return circleRectangleOverlapArea(cx, cy, sectionRadius(radius, z - zc), section);
  };
  // Kinks where the section circle touches an edge line or passes a corner.
  const double dx0 = cx - section.x_min;
  const double dx1 = section.x_max - cx;
  const double dy0 = cy - section.y_min;
  const double dy1 = section.y_max - cy;
  const std::array<double, 8> kinks{
      std::abs(dx0),        std::abs(dx1),        std::abs(dy0),        std::abs(dy1),
      std::hypot(dx0, dy0), std::hypot(dx0, dy1), std::hypot(dx1, dy0), std::hypot(dx1, dy1)};
  return integrateSections(area, zc, radius, kinks, lo, hi, options, error_estimate);
}

}  // namespace hmadem::analysis
