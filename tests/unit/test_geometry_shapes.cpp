// Sphere against each analytic wall shape in its own frame, against hand geometry: closest point,
// normal and overlap inside, outside, over rims and corners. Sizes are those of lab molds (0.1 m)
// and aggregate (10 mm); a hand value is reproduced to 1e-12 m, far below any physical length.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hmadem/geometry/box_wall.hpp"
#include "hmadem/geometry/cylinder_wall.hpp"
#include "hmadem/geometry/plane_wall.hpp"
#include "hmadem/geometry/plate_wall.hpp"

namespace hmadem {
namespace {

constexpr double kTol = 1e-12;  // m (and for unit normals, dimensionless)

template <class Shape>
std::vector<WallContactPoint> contactsOf(const Shape& shape, const Vec3& c, double r) {
  std::vector<WallContactPoint> out;
  shape.contacts(c, r, [&](const WallContactPoint& p) { out.push_back(p); });
  return out;
}

void expectContact(const WallContactPoint& got, const Vec3& point, const Vec3& normal,
                   double overlap) {
  EXPECT_NEAR((got.point - point).norm(), 0.0, kTol) << got.point.transpose();
  EXPECT_NEAR((got.normal - normal).norm(), 0.0, kTol) << got.normal.transpose();
  EXPECT_NEAR(got.overlap, overlap, kTol);
}

// Consistency every contact must have: the sphere centre lies along the normal from the point at
// distance R − overlap (or behind, for a centre that has crossed a one-sided surface).
void expectConsistent(const WallContactPoint& p, const Vec3& c, double r) {
  EXPECT_NEAR(p.normal.norm(), 1.0, kTol);
  EXPECT_GT(p.overlap, 0.0);
  const Vec3 along = p.point + (r - p.overlap) * p.normal;
  EXPECT_NEAR((along - c).norm(), 0.0, kTol);
}

TEST(PlaneWall, OverlapIsRadiusMinusHeightOnBothSidesOfTheSurface) {
  const PlaneWall plane;
  auto above = contactsOf(plane, Vec3(1.0, 2.0, 0.003), 0.01);
  ASSERT_EQ(above.size(), 1u);
  expectContact(above[0], Vec3(1.0, 2.0, 0.0), Vec3::UnitZ(), 0.007);
  auto sunk = contactsOf(plane, Vec3(0.0, 0.0, -0.5), 0.01);  // half-space: still pushed up
  ASSERT_EQ(sunk.size(), 1u);
  EXPECT_NEAR(sunk[0].overlap, 0.51, kTol);
  EXPECT_TRUE(contactsOf(plane, Vec3(0.0, 0.0, 0.01), 0.01).empty());  // just touching: no force
}

TEST(PlateWall, FaceRimAndCornerContacts) {
  const PlateWall plate{0.1, 0.05};
  const double r = 0.01;
  auto face = contactsOf(plate, Vec3(0.02, 0.01, 0.004), r);
  ASSERT_EQ(face.size(), 1u);
  expectContact(face[0], Vec3(0.02, 0.01, 0.0), Vec3::UnitZ(), 0.006);

  // Beyond the x edge: closest point on the rim, normal from the rim to the centre.
  const Vec3 c1(0.105, 0.0, 0.003);
  auto rim = contactsOf(plate, c1, r);
  ASSERT_EQ(rim.size(), 1u);
  const Vec3 d1(0.005, 0.0, 0.003);
  expectContact(rim[0], Vec3(0.1, 0.0, 0.0), d1.normalized(), r - d1.norm());

  // Beyond a corner: the corner itself, distance √(4² + 3² + 2²) mm = √29 mm.
  const Vec3 c2(0.104, 0.053, 0.002);
  auto corner = contactsOf(plate, c2, r);
  ASSERT_EQ(corner.size(), 1u);
  expectContact(corner[0], Vec3(0.1, 0.05, 0.0), Vec3(0.004, 0.003, 0.002) / std::sqrt(29e-6),
                r - std::sqrt(29e-6));
  for (const auto& p : {face[0], rim[0], corner[0]}) EXPECT_EQ(p.feature, 0u);

  EXPECT_TRUE(contactsOf(plate, Vec3(0.0, 0.0, 0.011), r).empty());    // above, out of reach
  EXPECT_TRUE(contactsOf(plate, Vec3(0.108, 0.0, 0.008), r).empty());  // √(64+64) mm > 10 mm
}

TEST(PlateWall, OneSidedPushesBackOnlyInsideTheFootprintTwoSidedAnswersBothSides) {
  const double r = 0.01;
  const PlateWall oneSided{0.1, 0.05, false};
  auto behind = contactsOf(oneSided, Vec3(0.0, 0.0, -0.004), r);
  ASSERT_EQ(behind.size(), 1u);
  expectContact(behind[0], Vec3::Zero(), Vec3::UnitZ(), 0.014);  // pushed back to the front
  EXPECT_TRUE(contactsOf(oneSided, Vec3(0.105, 0.0, -0.003), r).empty());
  EXPECT_TRUE(contactsOf(oneSided, Vec3(0.0, 0.0, -0.0101), r).empty());  // more than R behind

  const PlateWall twoSided{0.1, 0.05, true};
  auto below = contactsOf(twoSided, Vec3(0.0, 0.0, -0.004), r);
  ASSERT_EQ(below.size(), 1u);
  expectContact(below[0], Vec3::Zero(), -Vec3::UnitZ(), 0.006);
  const Vec3 c(0.105, 0.0, -0.003);
  auto rimBelow = contactsOf(twoSided, c, r);
  ASSERT_EQ(rimBelow.size(), 1u);
  expectConsistent(rimBelow[0], c, r);
  EXPECT_NEAR(rimBelow[0].overlap, r - std::sqrt(34e-6), kTol);
}

TEST(CylinderWall, InnerSurfaceNormalPointsToTheAxis) {
  const CylinderWall mold{0.075, 0.2};
  const double r = 0.01;
  for (double angle : {0.0, 0.5, 2.0, -2.7}) {
    const Vec3 radial(std::cos(angle), std::sin(angle), 0.0);
    const Vec3 c = 0.07 * radial + Vec3(0, 0, 0.1);
    auto p = contactsOf(mold, c, r);
    ASSERT_EQ(p.size(), 1u);
    expectContact(p[0], 0.075 * radial + Vec3(0, 0, 0.1), -radial, 0.005);
    // A centre that has crossed the surface is pushed back toward the axis (solid outside).
    auto crossed = contactsOf(mold, 0.078 * radial + Vec3(0, 0, 0.1), r);
    ASSERT_EQ(crossed.size(), 1u);
    EXPECT_NEAR(crossed[0].overlap, 0.013, kTol);
    EXPECT_NEAR((crossed[0].normal + radial).norm(), 0.0, kTol);
  }
  EXPECT_TRUE(contactsOf(mold, Vec3(0.06, 0.0, 0.1), r).empty());  // 15 mm from the surface
  EXPECT_TRUE(contactsOf(mold, Vec3(0.0, 0.0, 0.1), r).empty());   // on the axis
}

TEST(CylinderWall, BeyondTheEndsTheRimCircleIsTheClosestPoint) {
  const CylinderWall mold{0.075, 0.2};
  const double r = 0.01;
  const Vec3 top(0.07, 0.0, 0.203);
  auto atTop = contactsOf(mold, top, r);
  ASSERT_EQ(atTop.size(), 1u);
  const Vec3 dTop(-0.005, 0.0, 0.003);
  expectContact(atTop[0], Vec3(0.075, 0.0, 0.2), dTop.normalized(), r - dTop.norm());

  const Vec3 bottom(0.0, 0.072, -0.004);  // 3-4-5 triangle: 5 mm from the rim
  auto atBottom = contactsOf(mold, bottom, r);
  ASSERT_EQ(atBottom.size(), 1u);
  expectContact(atBottom[0], Vec3(0.0, 0.075, 0.0), Vec3(0.0, -0.6, -0.8), 0.005);
  EXPECT_TRUE(contactsOf(mold, Vec3(0.07, 0.0, 0.2095), r).empty());  // √(25+90.25) mm > 10
}

TEST(BoxWall, BottomEdgeAndCornerGiveOneTwoAndThreeContacts) {
  const BoxWall box{0.3, 0.2, 0.1};
  const double r = 0.01;
  auto middle = contactsOf(box, Vec3(0.0, 0.0, 0.005), r);
  ASSERT_EQ(middle.size(), 1u);
  expectContact(middle[0], Vec3::Zero(), Vec3::UnitZ(), 0.005);
  EXPECT_EQ(middle[0].feature, 0u);

  auto edge = contactsOf(box, Vec3(-0.145, 0.0, 0.004), r);
  ASSERT_EQ(edge.size(), 2u);
  expectContact(edge[0], Vec3(-0.145, 0.0, 0.0), Vec3::UnitZ(), 0.006);
  expectContact(edge[1], Vec3(-0.15, 0.0, 0.004), Vec3::UnitX(), 0.005);
  EXPECT_EQ(edge[1].feature, 1u);

  auto corner = contactsOf(box, Vec3(0.146, 0.097, 0.008), r);
  ASSERT_EQ(corner.size(), 3u);
  expectContact(corner[0], Vec3(0.146, 0.097, 0.0), Vec3::UnitZ(), 0.002);
  expectContact(corner[1], Vec3(0.15, 0.097, 0.008), -Vec3::UnitX(), 0.006);
  expectContact(corner[2], Vec3(0.146, 0.1, 0.008), -Vec3::UnitY(), 0.007);
  EXPECT_EQ(corner[1].feature, 2u);
  EXPECT_EQ(corner[2].feature, 4u);

  auto yMinus = contactsOf(box, Vec3(0.0, -0.095, 0.05), r);
  ASSERT_EQ(yMinus.size(), 1u);
  expectContact(yMinus[0], Vec3(0.0, -0.1, 0.05), Vec3::UnitY(), 0.005);
  EXPECT_EQ(yMinus[0].feature, 3u);

  // Above the top of a side: the rim, in a 3-4-5 triangle.
  auto rim = contactsOf(box, Vec3(-0.147, 0.0, 0.104), r);
  ASSERT_EQ(rim.size(), 1u);
  expectContact(rim[0], Vec3(-0.15, 0.0, 0.1), Vec3(0.6, 0.0, 0.8), 0.005);
  EXPECT_TRUE(contactsOf(box, Vec3(0.0, 0.0, 0.05), r).empty());
}

}  // namespace
}  // namespace hmadem
