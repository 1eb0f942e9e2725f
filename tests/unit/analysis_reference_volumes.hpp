#pragma once
// Reference volumes for the analysis tests, computed a different way from the library: the sphere
// is integrated as vertical chords 2·sqrt(R² − s²) over a horizontal domain (a disc or a
// rectangle) with nested tanh–sinh quadrature (Boost.Math), instead of horizontal sections over z
// with Gauss–Kronrod. Both are Monte-Carlo free.

#include <algorithm>
#include <boost/math/quadrature/tanh_sinh.hpp>
#include <cmath>
#include <vector>

namespace hmadem::analysis::reference {

// Integrates f over [a, b] split at `cuts`, with tanh–sinh (robust to endpoint singularities).
// Pieces narrower than 1e-12 of [a, b] are skipped: a cut that falls a rounding error from an
// end leaves a sliver on which Boost's tanh_sinh asserts (`m_abscissas[0][max_left_position] <
// 0`, found by the debug build; boostorg/math issues #108, #155 are of the same kind), and its
// integral is below 1e-12 of the whole.
template <class F>
double integratePieces(F f, double a, double b, std::vector<double> cuts) {
  cuts.push_back(a);
  cuts.push_back(b);
  std::sort(cuts.begin(), cuts.end());
  boost::math::quadrature::tanh_sinh<double> integrator;
  double total = 0.0;
  for (std::size_t i = 0; i + 1 < cuts.size(); ++i) {
    const double lo = std::max(cuts[i], a);
    const double hi = std::min(cuts[i + 1], b);
    if (hi - lo > 1e-12 * (b - a)) total += integrator.integrate(f, lo, hi, 1e-13);
  }
  return total;
}

// Volume of the sphere of radius R whose centre is at horizontal distance d from the z axis, inside
// the cylinder of radius rho about that axis (no bound in z). Polar coordinates (r, θ) about the
// axis: the chord at (r, θ) is 2·sqrt(R² − r² − d² + 2·r·d·cosθ) where positive.
inline double sphereInCylinder(double R, double d, double rho) {
  const double rLo = std::max(0.0, d - R);
  const double rHi = std::min(rho, d + R);
  if (rHi <= rLo) return 0.0;
  const auto ring = [&](double r) {
    const double c = std::clamp((r * r + d * d - R * R) / (2.0 * r * d), -1.0, 1.0);
    const double thetaMax = std::acos(c);
    const auto chord = [&](double theta) {
      return 2.0 * std::sqrt(std::max(R * R - r * r - d * d + 2.0 * r * d * std::cos(theta), 0.0));
    };
    if (thetaMax <= 0.0) return 0.0;
    return r * 2.0 * integratePieces(chord, 0.0, thetaMax, {});
  };
  return integratePieces(ring, rLo, rHi, {R - d});
}

// Volume of the sphere (centre cx, cy; radius R) above the rectangle [x0, x1] × [y0, y1] (no bound
// in z), as an iterated integral of chords, x outside, y inside.
inline double sphereInRectangle(double R, double cx, double cy, double x0, double x1, double y0,
                                double y1) {
  const auto column = [&](double x) {
    const double w = std::sqrt(std::max(R * R - (x - cx) * (x - cx), 0.0));
    const double lo = std::max(y0, cy - w);
    const double hi = std::min(y1, cy + w);
    if (hi <= lo) return 0.0;
    const auto chord = [&](double y) {
      return 2.0 * std::sqrt(std::max(R * R - (x - cx) * (x - cx) - (y - cy) * (y - cy), 0.0));
    };
    return integratePieces(chord, lo, hi, {});
  };
  std::vector<double> cuts;
  for (const double y : {y0, y1}) {
    const double dy = std::abs(y - cy);
    if (dy < R) {
      cuts.push_back(cx - std::sqrt(R * R - dy * dy));
      cuts.push_back(cx + std::sqrt(R * R - dy * dy));
    }
  }
  return integratePieces(column, std::max(x0, cx - R), std::min(x1, cx + R), cuts);
}

}  // namespace hmadem::analysis::reference
