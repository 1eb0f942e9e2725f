// Mass properties of the union of spheres against the closed form of two overlapping equal
// spheres: the union is two spheres less the lens counted twice, i.e. two spheres each cut by the
// mid-plane; every moment is a polynomial integral over the cut sphere's slices.

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include "hmadem/geometry/clump_shape.hpp"
#include "hmadem/geometry/sphere_union_mass.hpp"

namespace hmadem {
namespace {

struct TwoSphereClosedForm {
  double volume, axialInertia, transverseInertia;  // per unit density, about the centroid
};

// Equal spheres of radius r, centres at z = ±d/2 (d < 2r). The upper half is the sphere centred
// at c = d/2 kept for z ≥ 0; with u = z − c ∈ [−c, r] its slice radius is ρ² = r² − u².
TwoSphereClosedForm twoSpheres(double r, double d) {
  const double c = 0.5 * d;
  auto between = [&](auto f) { return f(r) - f(-c); };
  const double slices = between([&](double u) { return r * r * u - u * u * u / 3.0; });
  const double rho4 = between([&](double u) {
    return std::pow(r, 4) * u - 2.0 * r * r * std::pow(u, 3) / 3.0 + std::pow(u, 5) / 5.0;
  });
  const double z2rho2 = between([&](double u) {
    return r * r * std::pow(u, 3) / 3.0 - std::pow(u, 5) / 5.0 + c * r * r * u * u -
           c * std::pow(u, 4) / 2.0 + c * c * r * r * u - c * c * std::pow(u, 3) / 3.0;
  });
  // A disc of radius ρ: ∫(x² + y²) dA = πρ⁴/2, ∫x² dA = πρ⁴/4.
  return {2.0 * kPi * slices, 2.0 * kPi / 2.0 * rho4, 2.0 * (kPi / 4.0 * rho4 + kPi * z2rho2)};
}

TEST(ClumpMassProperties, TwoOverlappingSpheresMatchTheLensClosedForm) {
  const double r = 1.0, d = 1.2;
  const TwoSphereClosedForm exact = twoSpheres(r, d);
  // The slice integrals against the textbook lens volume π(4r + d)(2r − d)²/12 (round-off).
  const double lens = kPi * (4.0 * r + d) * std::pow(2.0 * r - d, 2) / 12.0;
  EXPECT_NEAR(exact.volume, 2.0 * 4.0 / 3.0 * kPi - lens, 1e-12);

  // Tilted off the grid axes so the quadrature sees a general tensor.
  const Vec3 axis = Vec3(1.0, 2.0, 2.0).normalized();
  const Vec3 shift(0.3, -0.2, 0.7);
  const SphereUnionMass m =
      sphereUnionMass({shift + 0.5 * d * axis, shift - 0.5 * d * axis}, {r, r});
  const PrincipalAxes p = principalAxes(m.inertia);
  std::cout << "relative errors: volume " << m.volume / exact.volume - 1.0 << ", axial "
            << p.moments[0] / exact.axialInertia - 1.0 << ", transverse "
            << p.moments[1] / exact.transverseInertia - 1.0 << "\n";
  // Default resolution (400 cells): relative error below 1e-4 on every quantity.
  EXPECT_NEAR(m.volume / exact.volume, 1.0, 1e-4);
  EXPECT_NEAR((m.centroid - shift).norm(), 0.0, 1e-4 * r);
  EXPECT_NEAR(p.moments[0] / exact.axialInertia, 1.0, 1e-4);
  EXPECT_NEAR(p.moments[1] / exact.transverseInertia, 1.0, 1e-4);
  EXPECT_NEAR(p.moments[2] / exact.transverseInertia, 1.0, 1e-4);
  EXPECT_NEAR(std::abs(p.axes.col(0).dot(axis)), 1.0, 1e-6);  // symmetry axis recovered
  // The sum of the spheres would be wrong by the lens: 3 % here, far outside the tolerance.
  EXPECT_GT(std::abs(2.0 * 4.0 / 3.0 * kPi / exact.volume - 1.0), 0.02);
}

TEST(ClumpMassProperties, QuadratureConverges) {
  const TwoSphereClosedForm exact = twoSpheres(1.0, 1.5);
  double previous = 1.0;
  for (int cells : {50, 100, 200, 400}) {
    const SphereUnionMass m =
        sphereUnionMass({Vec3(0, 0, 0.75), Vec3(0, 0, -0.75)}, {1.0, 1.0}, {cells});
    const double error = std::abs(m.volume / exact.volume - 1.0) +
                         std::abs(m.inertia(0, 0) / exact.transverseInertia - 1.0);
    EXPECT_LT(error, previous);  // each doubling of resolution lowers the error
    previous = error;
  }
  EXPECT_LT(previous, 1e-4);
}

TEST(ClumpMassProperties, ElongatedShapesHaveUnitEquivalentDiameterAndTheirAspect) {
  for (double aspect : {2.0, 3.0}) {
    const ClumpShape shape = elongatedClumpShape(aspect);
    const SphereUnionMass m = sphereUnionMass(shape.offset, shape.radius);
    // D_e = 1 ⇒ V = π/6 (quadrature accuracy 1e-4); centred and in principal axes.
    EXPECT_NEAR(m.volume / (kPi / 6.0), 1.0, 1e-4);
    EXPECT_NEAR(m.centroid.norm(), 0.0, 1e-6);
    EXPECT_NEAR(m.inertia(0, 1), 0.0, 1e-8);
    EXPECT_NEAR(m.inertia(0, 0) / shape.principalInertia[0], 1.0, 1e-4);
    EXPECT_NEAR(shape.aspectRatio(), aspect, 1e-9);
    // Long axis first: the smallest moment.
    EXPECT_LT(shape.principalInertia[0], shape.principalInertia[1]);
  }
}

}  // namespace
}  // namespace hmadem
