#include "hmadem/geometry/clump_shape.hpp"

#include <cmath>
#include <stdexcept>

#include <fmt/core.h>

namespace hmadem {

double ClumpShape::aspectRatio() const {
  Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
  for (std::size_t m = 0; m < members(); ++m) {
    lo = lo.cwiseMin(offset[m] - Vec3::Constant(radius[m]));
    hi = hi.cwiseMax(offset[m] + Vec3::Constant(radius[m]));
  }
  const Vec3 extent = hi - lo;
  return extent.maxCoeff() / extent.minCoeff();
}

ClumpShape makeClumpShape(std::string name, const std::vector<Vec3>& centres,
                          const std::vector<double>& radii, SphereUnionSettings settings) {
  const SphereUnionMass union_ = sphereUnionMass(centres, radii, settings);
  const PrincipalAxes axes = principalAxes(union_.inertia);
  // D_e of the union; lengths scale by 1/D_e, volume by D_e⁻³, inertia by D_e⁻⁵.
  const double diameter = std::cbrt(6.0 * union_.volume / kPi);
  ClumpShape shape;
  shape.name = std::move(name);
  for (std::size_t s = 0; s < centres.size(); ++s) {
    shape.offset.push_back(axes.axes.transpose() * (centres[s] - union_.centroid) / diameter);
    shape.radius.push_back(radii[s] / diameter);
  }
  shape.principalInertia = axes.moments / std::pow(diameter, 5);
  return shape;
}

ClumpShape elongatedClumpShape(double aspectRatio, int spheres) {
  if (!(aspectRatio >= 1.0)) throw std::invalid_argument("elongatedClumpShape: aspect < 1");
  const int n = spheres > 0 ? spheres : static_cast<int>(std::lround(2.0 * aspectRatio - 1.0));
  if (n < 2 && aspectRatio > 1.0) {
    throw std::invalid_argument("elongatedClumpShape: an elongated clump needs two spheres");
  }
  // Radius 1: length 2 + (n − 1)·spacing = 2·aspect.
  const double spacing = n > 1 ? 2.0 * (aspectRatio - 1.0) / (n - 1) : 0.0;
  std::vector<Vec3> centres;
  std::vector<double> radii;
  for (int k = 0; k < n; ++k) {
    centres.emplace_back((k - 0.5 * (n - 1)) * spacing, 0.0, 0.0);
    radii.push_back(1.0);
  }
  return makeClumpShape(fmt::format("elongated-{:g}", aspectRatio), centres, radii);
}

}  // namespace hmadem
