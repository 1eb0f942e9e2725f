#include "hmadem/geometry/sphere_union_mass.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <utility>

#include <stdexcept>

namespace hmadem {

SphereUnionMass sphereUnionMass(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                                SphereUnionSettings settings) {
  if (centres.empty() || centres.size() != radii.size() || settings.cellsAcross < 1) {
    throw std::invalid_argument("sphereUnionMass: needs matching, non-empty centres and radii");
  }
  Vec3 lo = centres[0], hi = centres[0];
  for (std::size_t s = 0; s < centres.size(); ++s) {
    lo = lo.cwiseMin(centres[s] - Vec3::Constant(radii[s]));
    hi = hi.cwiseMax(centres[s] + Vec3::Constant(radii[s]));
  }
  const double h = std::max(hi.x() - lo.x(), hi.y() - lo.y()) / settings.cellsAcross;
  const int nx = static_cast<int>(std::ceil((hi.x() - lo.x()) / h));
  const int ny = static_cast<int>(std::ceil((hi.y() - lo.y()) / h));

  // Raw moments about the origin: m0 = ∫1, m1 = ∫r, m2 = ∫ r rᵀ.
  double m0 = 0.0;
  Vec3 m1 = Vec3::Zero();
  Mat3 m2 = Mat3::Zero();
  std::vector<std::pair<double, double>> intervals;
  intervals.reserve(centres.size());
  for (int ix = 0; ix < nx; ++ix) {
    const double x = lo.x() + (ix + 0.5) * h;
    for (int iy = 0; iy < ny; ++iy) {
      const double y = lo.y() + (iy + 0.5) * h;
      intervals.clear();
      for (std::size_t s = 0; s < centres.size(); ++s) {
        const double dx = x - centres[s].x(), dy = y - centres[s].y();
        const double q = radii[s] * radii[s] - dx * dx - dy * dy;
        if (q <= 0.0) continue;
        const double half = std::sqrt(q);
        intervals.emplace_back(centres[s].z() - half, centres[s].z() + half);
      }
      if (intervals.empty()) continue;
      std::sort(intervals.begin(), intervals.end());
      // Merge overlapping chords: the union counts each z once.
      double l0 = 0.0, l1 = 0.0, l2 = 0.0;
      double a = intervals[0].first, b = intervals[0].second;
      auto close = [&]() {
        l0 += b - a;
        l1 += 0.5 * (b * b - a * a);
        l2 += (b * b * b - a * a * a) / 3.0;
      };
      for (std::size_t k = 1; k < intervals.size(); ++k) {
        if (intervals[k].first <= b) {
          b = std::max(b, intervals[k].second);
        } else {
          close();
          a = intervals[k].first;
          b = intervals[k].second;
        }
      }
      close();
      const double w = h * h;
      m0 += w * l0;
      m1 += w * Vec3(x * l0, y * l0, l1);
      m2(0, 0) += w * x * x * l0;
      m2(1, 1) += w * y * y * l0;
      m2(2, 2) += w * l2;
      m2(0, 1) += w * x * y * l0;
      m2(0, 2) += w * x * l1;
      m2(1, 2) += w * y * l1;
    }
  }
  m2(1, 0) = m2(0, 1);
  m2(2, 0) = m2(0, 2);
  m2(2, 1) = m2(1, 2);

  SphereUnionMass out;
  out.volume = m0;
  out.centroid = m1 / m0;
  // Second moment about the centroid, then I = tr(S)·𝟙 − S.
  const Mat3 s = m2 - m0 * out.centroid * out.centroid.transpose();
  out.inertia = s.trace() * Mat3::Identity() - s;
  return out;
}

PrincipalAxes principalAxes(const Mat3& inertia) {
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(inertia);
  PrincipalAxes out;
  out.moments = solver.eigenvalues();
  out.axes = solver.eigenvectors();
  if (out.axes.determinant() < 0.0) out.axes.col(2) = -out.axes.col(2);
  return out;
}

}  // namespace hmadem
