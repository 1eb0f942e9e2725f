// Exact volumes of a sphere cut by planes, a coaxial cylinder and a rectangular prism
// (analysis/sphere_volumes.hpp) against closed forms and against an independent quadrature.

#include <gtest/gtest.h>

#include <cmath>

#include "analysis_reference_volumes.hpp"
#include "hmadem/analysis/circle_sections.hpp"
#include "hmadem/analysis/sphere_volumes.hpp"

namespace hmadem::analysis {
namespace {

constexpr double kR = 2.5e-3;  // a 5 mm particle, in metres

TEST(CircleSections, LensOfTwoUnitCirclesOneApart) {
  // Two unit circles with centres 1 apart overlap in 2π/3 − √3/2 (each segment subtends 120°).
  EXPECT_NEAR(circleDiscOverlapArea(1.0, 1.0, 1.0), 2.0 * kPi / 3.0 - std::sqrt(3.0) / 2.0,
              1e-14);                                                    // rounding
  EXPECT_NEAR(circleDiscOverlapArea(0.5, 2.0, 1.2), kPi * 0.25, 1e-15);  // contained
  EXPECT_EQ(circleDiscOverlapArea(0.5, 2.0, 2.5), 0.0);                  // apart
}

TEST(CircleSections, CircleInRectangleQuadrantAndStrip) {
  const double r = 1.3;
  // Centred on a corner: one quarter of the disc.
  EXPECT_NEAR(circleRectangleOverlapArea(0.0, 0.0, r, {0.0, 10.0, 0.0, 10.0}), kPi * r * r / 4.0,
              1e-14);  // rounding
  // Strip |x| ≤ a: 2·(a·sqrt(r² − a²) + r²·asin(a/r)).
  const double a = 0.4;
  EXPECT_NEAR(circleRectangleOverlapArea(0.0, 0.0, r, {-a, a, -10.0, 10.0}),
              2.0 * (a * std::sqrt(r * r - a * a) + r * r * std::asin(a / r)), 1e-14);
  // Square inscribed in the circle: its own area 2r².
  const double h = r / std::sqrt(2.0);
  EXPECT_NEAR(circleRectangleOverlapArea(0.0, 0.0, r, {-h, h, -h, h}), 2.0 * r * r, 1e-13);
}

TEST(SphereVolumes, OnePlaneCutsACap) {
  // The cap above the plane at distance a from the centre is π(R − a)²(2R + a)/3.
  for (const double a : {-0.9 * kR, -0.3 * kR, 0.0, 0.5 * kR, 0.99 * kR}) {
    const double zc = 0.04;
    const double above = kPi * (kR - a) * (kR - a) * (2.0 * kR + a) / 3.0;
    EXPECT_NEAR(sphereVolumeBelow(zc, kR, zc + a), sphereVolume(kR) - above,
                1e-13 * sphereVolume(kR));  // rounding of a closed form
  }
  EXPECT_EQ(sphereVolumeBelow(0.0, kR, -kR), 0.0);
  EXPECT_EQ(sphereVolumeBelow(0.0, kR, 2.0 * kR), sphereVolume(kR));  // whole: exact
}

TEST(SphereVolumes, TwoPlanesCutASymmetricSlab) {
  // |z − zc| ≤ a holds π∫(R² − u²)du = 2π(R²a − a³/3).
  for (const double a : {0.1 * kR, 0.5 * kR, 0.95 * kR}) {
    const double zc = 0.01;
    EXPECT_NEAR(sphereSlabVolume(zc, kR, zc - a, zc + a),
                2.0 * kPi * (kR * kR * a - a * a * a / 3.0), 1e-13 * sphereVolume(kR));
  }
}

TEST(SphereVolumes, SphereOnTheAxisOfACylinderIsTheNapkinRingComplement) {
  // The part of the sphere outside r < ρ is a napkin ring of height h = 2·sqrt(R² − ρ²), whose
  // volume is πh³/6 whatever R (the napkin-ring problem); so inside: 4π/3·(R³ − (R² − ρ²)^{3/2}).
  for (const double f : {0.05, 0.3, 0.7, 0.999}) {
    const double rho = f * kR;
    const double expected = 4.0 * kPi / 3.0 * (kR * kR * kR - std::pow(kR * kR - rho * rho, 1.5));
    const Vec3 centre(0.0, 0.0, 0.05);
    EXPECT_NEAR(sphereCylinderSlabVolume(centre, kR, rho, 0.0, 1.0), expected,
                1e-13 * sphereVolume(kR));
    // Off the axis by 1e-6·R the volume changes by O(d²) only: the quadrature path must agree.
    const Vec3 nudged(1e-6 * kR, 0.0, 0.05);
    EXPECT_NEAR(sphereCylinderSlabVolume(nudged, kR, rho, 0.0, 1.0), expected,
                1e-9 * sphereVolume(kR));
  }
}

TEST(SphereVolumes, SphereWhollyInsideOrOutsideACylinder) {
  const double rho = 10.0 * kR;
  EXPECT_EQ(sphereCylinderSlabVolume({8.0 * kR, 1.0 * kR, 0.0}, kR, rho, -1.0, 1.0),
            sphereVolume(kR));
  EXPECT_EQ(sphereCylinderSlabVolume({11.0 * kR, 0.0, 0.0}, kR, rho, -1.0, 1.0), 0.0);
  // Inside the wall but cut by the planes: the slab's closed form.
  EXPECT_EQ(sphereCylinderSlabVolume({2.0 * kR, 0.0, 0.0}, kR, rho, -0.5 * kR, 0.2 * kR),
            sphereSlabVolume(0.0, kR, -0.5 * kR, 0.2 * kR));
}

TEST(SphereVolumes, OffAxisSphereInACylinderMatchesAnIndependentQuadrature) {
  // Reference: chords integrated over the disc in polar coordinates with tanh–sinh (see
  // analysis_reference_volumes.hpp). Requirement of issue 7: error below 1e-6 of the sphere
  // volume; the two methods agree to 1e-9 of it.
  const double V = sphereVolume(kR);
  double worst = 0.0;
  for (const double rho : {0.4 * kR, 1.0 * kR, 3.0 * kR, 30.0 * kR}) {
    for (const double d : {0.2 * kR, 0.6 * rho, rho - 0.5 * kR, rho, rho + 0.7 * kR}) {
      if (d <= 0.0) continue;
      double estimate = 0.0;
      const double volume =
          sphereCylinderSlabVolume({d, 0.0, 0.0}, kR, rho, -1.0, 1.0, {}, &estimate);
      const double expected = reference::sphereInCylinder(kR, d, rho);
      EXPECT_NEAR(volume, expected, 1e-9 * V) << "rho/R " << rho / kR << " d/R " << d / kR;
      EXPECT_LT(estimate, 1e-6 * V);
      worst = std::max(worst, std::abs(volume - expected) / V);
    }
  }
  std::printf("largest |cylinder volume - reference| / sphere volume: %.2e\n", worst);
}

TEST(SphereVolumes, AnnulusIsTheDifferenceOfTwoCylindersAndSumsToTheSphere) {
  // Rings that cover the whole sphere add up to its volume (to the quadrature tolerance).
  const Vec3 centre(4.0 * kR, -1.0 * kR, 0.0);
  const double radii[] = {2.0 * kR, 3.3 * kR, 4.1 * kR, 5.0 * kR, 8.0 * kR};
  double sum = 0.0;
  double inner = 0.0;
  for (const double rho : radii) {
    const double outer = sphereCylinderSlabVolume(centre, kR, rho, -1.0, 1.0);
    EXPECT_GE(outer - inner, 0.0);
    sum += outer - inner;
    inner = outer;
  }
  EXPECT_NEAR(sum, sphereVolume(kR), 1e-12 * sphereVolume(kR));
}

TEST(SphereVolumes, SphereOnARectangleCornerOrEdge) {
  // Centred on the corner of a quadrant prism: exactly 1/4 of the sphere; on a face: 1/2; on a
  // corner of the prism's bottom as well: 1/8. Tolerance: the quadrature's, 1e-10 relative.
  const double V = sphereVolume(kR);
  const Rectangle quadrant{0.0, 10.0 * kR, 0.0, 10.0 * kR};
  EXPECT_NEAR(sphereBoxVolume({0.0, 0.0, 0.0}, kR, quadrant, -1.0, 1.0), V / 4.0, 1e-10 * V);
  EXPECT_NEAR(sphereBoxVolume({0.0, 4.0 * kR, 0.0}, kR, quadrant, -1.0, 1.0), V / 2.0, 1e-10 * V);
  EXPECT_NEAR(sphereBoxVolume({0.0, 0.0, 0.0}, kR, quadrant, 0.0, 1.0), V / 8.0, 1e-10 * V);
  EXPECT_EQ(sphereBoxVolume({3.0 * kR, 3.0 * kR, 0.0}, kR, quadrant, -1.0, 1.0), V);
  EXPECT_EQ(sphereBoxVolume({-1.5 * kR, 3.0 * kR, 0.0}, kR, quadrant, -1.0, 1.0), 0.0);
}

TEST(SphereVolumes, SphereInARectangleMatchesAnIndependentQuadrature) {
  const double V = sphereVolume(kR);
  const Rectangle narrow{-0.7 * kR, 1.1 * kR, -0.4 * kR, 3.0 * kR};
  for (const Vec3& c : {Vec3(0.3 * kR, 0.2 * kR, 0.0), Vec3(1.0 * kR, -0.2 * kR, 0.0),
                        Vec3(-0.9 * kR, 2.6 * kR, 0.0)}) {
    double estimate = 0.0;
    const double volume = sphereBoxVolume(c, kR, narrow, -1.0, 1.0, {}, &estimate);
    const double expected = reference::sphereInRectangle(kR, c.x(), c.y(), narrow.x_min,
                                                         narrow.x_max, narrow.y_min, narrow.y_max);
    EXPECT_NEAR(volume, expected, 1e-9 * V);  // two quadratures, each far below 1e-9
    EXPECT_LT(estimate, 1e-6 * V);
  }
}

}  // namespace
}  // namespace hmadem::analysis
