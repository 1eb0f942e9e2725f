// The 32-plate mold of chapter 7 of the founding document against the analytic cylinder. Each
// plate is tangent to the circle of radius R, so the faceted wall lies between R and
// R / cos(π/N). For a centre at distance ρ from the axis and angle ψ from the nearest plate's
// centre line, its distance to that plate is R − ρ cos ψ, against R − ρ for the cylinder: the
// faceted overlap is smaller by ρ (1 − cos ψ) ≤ ρ (1 − cos(π/N)) — 0.36 mm at R = 75 mm,
// N = 32 — and its normal turns by at most π/N = 5.6°. That is the faceting error tested here.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <vector>

#include "hmadem/geometry/cylinder_wall.hpp"
#include "hmadem/geometry/wall_factory.hpp"

namespace hmadem {
namespace {

constexpr double kTol = 1e-12;  // m

TEST(FacetedMold, ThirtyTwoPlatesAgreeWithTheAnalyticCylinderWithinTheFacetingError) {
  const double R = 0.075, H = 0.15, r = 0.005;
  const int N = 32;
  const Wall faceted = makeFacetedCylinder(R, H, N);
  const Wall analytic = makeCylinderMold(R, H, Vec3::Zero());
  ASSERT_EQ(std::get<MeshWall>(faceted.shape).mesh->size(), 64u);  // two triangles a plate

  const double sag = 1.0 - std::cos(kPi / N);  // faceting error per metre of ρ
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  double worstShortfall = 0.0;
  int twoPlate = 0;
  for (int k = 0; k < 20000; ++k) {
    const double phi = 2.0 * kPi * unit(rng);
    const double rho = R - r * unit(rng);  // inside, within reach of the analytic surface
    const Vec3 c(rho * std::cos(phi), rho * std::sin(phi), r + (H - 2 * r) * unit(rng));
    std::vector<WallContactPoint> a, f;
    analytic.forEachContact(c, r, [&](const WallContactPoint& p) { a.push_back(p); });
    faceted.forEachContact(c, r, [&](const WallContactPoint& p) { f.push_back(p); });
    ASSERT_EQ(a.size(), 1u);
    const double bound = rho * sag;
    if (a[0].overlap > bound + kTol) {
      ASSERT_FALSE(f.empty()) << c.transpose();
    }
    if (f.empty()) continue;
    ASSERT_LE(f.size(), 2u);  // near a plate junction both plates push, as in the seed's setup
    twoPlate += f.size() == 2;
    const auto deepest = *std::max_element(f.begin(), f.end(),
                                           [](auto& x, auto& y) { return x.overlap < y.overlap; });
    EXPECT_LE(deepest.overlap, a[0].overlap + kTol);
    EXPECT_GE(deepest.overlap, a[0].overlap - bound - kTol);
    EXPECT_LE(std::acos(std::clamp(deepest.normal.dot(a[0].normal), -1.0, 1.0)),
              kPi / N + 1e-9);  // rad
    worstShortfall = std::max(worstShortfall, a[0].overlap - deepest.overlap);
  }
  // The bound is reached, not just respected: the sample spans whole plates.
  EXPECT_GT(worstShortfall, 0.9 * (R - r) * sag);
  EXPECT_GT(twoPlate, 0);
  std::printf("faceting: worst overlap shortfall %.3e m, bound R(1 - cos(pi/32)) = %.3e m\n",
              worstShortfall, R * sag);
}

TEST(FacetedMold, AtEachPlateCentreTheFacetedMoldIsExact) {
  const double R = 0.075, H = 0.15, r = 0.005;
  const int N = 32;
  const Wall faceted = makeFacetedCylinder(R, H, N, Vec3(0.1, 0.2, 0.0));
  for (int k = 0; k < N; ++k) {
    const double phi = 2.0 * kPi * k / N;
    const Vec3 radial(std::cos(phi), std::sin(phi), 0.0);
    const Vec3 c = Vec3(0.1, 0.2, 0.07) + (R - 0.003) * radial;
    std::vector<WallContactPoint> f;
    faceted.forEachContact(c, r, [&](const WallContactPoint& p) { f.push_back(p); });
    ASSERT_EQ(f.size(), 1u) << "plate " << k;
    EXPECT_NEAR(f[0].overlap, r - 0.003, kTol);
    EXPECT_NEAR((f[0].normal + radial).norm(), 0.0, kTol);
  }
}

}  // namespace
}  // namespace hmadem
