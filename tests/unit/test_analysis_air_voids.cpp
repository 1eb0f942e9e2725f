// Air voids by layers and regions (analysis/air_void_distribution.hpp): exact splitting of
// particles across pieces, conservation (layers = regions = total), heterogeneity of a lattice,
// particles cut by the specimen bounds, eq. 4-1 and eq. 7.1.

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <numeric>
#include <random>

#include "analysis_reference_volumes.hpp"
#include "hmadem/analysis/air_void_distribution.hpp"
#include "hmadem/analysis/heterogeneity_index.hpp"
#include "hmadem/core/error.hpp"

namespace hmadem::analysis {
namespace {

constexpr double mm = 1e-3;

SpecimenBounds cylinder(double diameter_mm, double height_mm, double bottom_mm = 0.0) {
  SpecimenBounds b;
  b.shape = SpecimenShape::cylinder;
  b.diameter_m = diameter_mm * mm;
  b.height_m = height_mm * mm;
  b.bottom_m = bottom_mm * mm;
  return b;
}

SpecimenBounds box(double length_mm, double width_mm, double height_mm) {
  SpecimenBounds b;
  b.shape = SpecimenShape::box;
  b.length_m = length_mm * mm;
  b.width_m = width_mm * mm;
  b.height_m = height_mm * mm;
  return b;
}

double sumOf(const std::vector<AirVoidPiece>& pieces) {
  double sum = 0.0;
  for (const AirVoidPiece& p : pieces) sum += p.coarse_volume_m3;
  return sum;
}

// Simple cubic lattice of spacing s (spheres of radius 0.475·s touching nowhere) filling
// |x|, |y| < half (or the disc of that radius) and 0 < z < height.
std::vector<SphereParticle> lattice(double half_mm, double height_mm, bool roundMold,
                                    double spacing_mm = 2.0) {
  std::vector<SphereParticle> spheres;
  const double r = 0.475 * spacing_mm;
  const double s = spacing_mm;
  for (double x = -half_mm + s / 2.0; x < half_mm; x += s) {
    for (double y = -half_mm + s / 2.0; y < half_mm; y += s) {
      if (roundMold && std::hypot(x, y) + r > half_mm) continue;
      for (double z = s / 2.0; z < height_mm; z += s) {
        spheres.push_back({Vec3(x, y, z) * mm, r * mm});
      }
    }
  }
  return spheres;
}

TEST(AirVoids, SphereStraddlingThreeLayersAndThreeRingsIsSplitExactly) {
  // 150 mm mold, 100 mm high from z = 10 mm, 10 layers of 10 mm, rings r_k = 75·sqrt(k/6) mm
  // (30.6, 43.3, ...). A 10 mm sphere at height 47 mm (layers 2–4) and radius 35.4 mm (rings 0–2).
  const SpecimenBounds bounds = cylinder(150.0, 100.0, 10.0);
  const double R = 10.0 * mm;
  const SphereParticle p{Vec3(35.0, 5.0, 47.0) * mm, R};
  const AirVoidDistribution d = airVoidDistribution({p}, bounds, {});
  const double V = sphereVolume(R);
  for (const AirVoidPiece& layer : d.layers) {
    // Wholly inside the wall: each layer holds the sphere's slab, a closed form.
    EXPECT_NEAR(layer.coarse_volume_m3,
                sphereSlabVolume(p.centre_m.z(), R, layer.lower_m, layer.upper_m), 1e-12 * V);
  }
  EXPECT_GT(d.layers[2].coarse_volume_m3, 0.0);
  EXPECT_GT(d.layers[4].coarse_volume_m3, 0.0);
  const double dist = std::hypot(35.0, 5.0) * mm;
  for (std::size_t k = 0; k < d.regions.size(); ++k) {
    // Independent reference: chords over the disc, tanh–sinh (analysis_reference_volumes.hpp).
    const AirVoidPiece& ring = d.regions[k];
    const double expected = reference::sphereInCylinder(R, dist, ring.upper_m) -
                            reference::sphereInCylinder(R, dist, ring.lower_m);
    EXPECT_NEAR(ring.coarse_volume_m3, expected, 1e-9 * V) << "ring " << k;
  }
  EXPECT_NEAR(d.regions[1].upper_m, 75.0 * std::sqrt(2.0 / 6.0) * mm, 1e-15);
  EXPECT_GT(d.regions[0].coarse_volume_m3, 0.0);
  EXPECT_GT(d.regions[2].coarse_volume_m3, 0.0);
  EXPECT_EQ(d.particles_inside, 1u);
  EXPECT_NEAR(d.coarse_volume_m3, V, 1e-12 * V);
}

// 10,000 random spheres, radius 1–6 mm, many cut by the wall, the bottom or the top.
std::vector<SphereParticle> randomSpheres(double half_mm, double height_mm) {
  std::mt19937_64 engine(7);
  std::uniform_real_distribution<double> across(-half_mm - 4.0, half_mm + 4.0);
  std::uniform_real_distribution<double> up(-4.0, height_mm + 4.0);
  std::uniform_real_distribution<double> size(1.0, 6.0);
  std::vector<SphereParticle> spheres;
  while (spheres.size() < 10000) {
    const Vec3 c(across(engine), across(engine), up(engine));
    spheres.push_back({c * mm, size(engine) * mm});
  }
  return spheres;
}

void expectLayersEqualRegionsEqualTotal(const std::vector<SphereParticle>& spheres,
                                        const SpecimenBounds& bounds, const char* name) {
  const auto start = std::chrono::steady_clock::now();
  const AirVoidDistribution d = airVoidDistribution(spheres, bounds, {});
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf(
      "%s: %zu particles (%zu cut by the bounds) in %.3f s; quadrature error estimate %.1e "
      "of the particle volume\n",
      name, d.particles, d.particles_partly_outside, seconds,
      d.quadrature_error_m3 / d.coarse_volume_m3);
  // Layers and regions are integrated separately; they agree to the quadrature tolerance.
  EXPECT_NEAR(sumOf(d.layers), d.coarse_volume_m3, 1e-9 * d.coarse_volume_m3);
  EXPECT_NEAR(sumOf(d.regions), d.coarse_volume_m3, 1e-12 * d.coarse_volume_m3);
  // Every particle's volume is either inside or reported outside.
  double all = 0.0;
  for (const SphereParticle& p : spheres) all += sphereVolume(p.radius_m);
  EXPECT_NEAR(d.coarse_volume_m3 + d.volume_outside_m3, all, 1e-12 * all);
  EXPECT_EQ(d.particles_inside + d.particles_partly_outside + d.particles_outside, d.particles);
  EXPECT_GT(d.particles_partly_outside, 500u);
  // Equal volumes: the mean of the layers' (and regions') air voids is the specimen's.
  double meanLayers = 0.0;
  for (const AirVoidPiece& p : d.layers)
    meanLayers += p.air_voids / static_cast<double>(d.layers.size());
  double meanRegions = 0.0;
  for (const AirVoidPiece& p : d.regions)
    meanRegions += p.air_voids / static_cast<double>(d.regions.size());
  EXPECT_NEAR(meanLayers, d.air_voids, 1e-9);
  EXPECT_NEAR(meanRegions, d.air_voids, 1e-12);
}

TEST(AirVoids, LayerSumEqualsRegionSumEqualsTotalInACylinder) {
  expectLayersEqualRegionsEqualTotal(randomSpheres(75.0, 115.0), cylinder(150.0, 115.0),
                                     "cylinder");
}

TEST(AirVoids, LayerSumEqualsRegionSumEqualsTotalInABox) {
  expectLayersEqualRegionsEqualTotal(randomSpheres(62.5, 115.0), box(125.0, 100.0, 115.0), "box");
}

double cylinderLatticeHiVertical() {
  return airVoidDistribution(lattice(50.0, 20.0, true), cylinder(100.0, 20.0), {}).hi_vertical;
}

TEST(AirVoids, RegularLatticeIsHomogeneous) {
  const double phi = 4.0 / 3.0 * kPi * std::pow(0.95, 3) / 8.0;  // one 0.95 mm sphere per 2 mm cell
  // Vertical: layers 2 mm thick each hold one lattice plane, so HI is 0 up to rounding.
  const AirVoidDistribution square =
      airVoidDistribution(lattice(30.0, 20.0, false), box(60.0, 60.0, 20.0), {});
  EXPECT_NEAR(square.air_voids, 1.0 - phi, 1e-12);
  EXPECT_LT(square.hi_vertical, 1e-12);
  EXPECT_NEAR(cylinderLatticeHiVertical(), 0.0, 1e-12);

  // Lateral: the nested rectangles cut the lattice at arbitrary phases, so a lattice has a
  // discreteness HI of the order of spacing / region width, which vanishes as the lattice is
  // refined (measured in a 60 mm box: 0.057 at 2 mm spacing, 0.0038 at 0.25 mm).
  AirVoidParameters oneLayer;
  oneLayer.layers = 1;
  const AirVoidDistribution coarse =
      airVoidDistribution(lattice(30.0, 2.0, false, 2.0), box(60.0, 60.0, 2.0), oneLayer);
  const AirVoidDistribution fine =
      airVoidDistribution(lattice(30.0, 0.25, false, 0.25), box(60.0, 60.0, 0.25), oneLayer);
  std::printf("lattice in a 60 mm box: lateral HI %.4f (2 mm spacing), %.4f (0.25 mm)\n",
              coarse.hi_lateral, fine.hi_lateral);
  EXPECT_LT(fine.hi_lateral, 0.005);
  EXPECT_LT(fine.hi_lateral, coarse.hi_lateral / 5.0);

  // In a cylinder the square lattice cannot fill the curved wall: the outer ring is looser (a
  // wall effect, as in a mold); the inner rings agree to 0.2 % air voids (measured 0.1 %).
  const AirVoidDistribution round =
      airVoidDistribution(lattice(30.0, 0.5, true, 0.5), cylinder(60.0, 0.5), oneLayer);
  for (std::size_t k = 0; k + 1 < round.regions.size(); ++k) {
    EXPECT_NEAR(round.regions[k].air_voids, round.regions[0].air_voids, 0.002) << "ring " << k;
  }
  EXPECT_GT(round.regions.back().air_voids, round.regions[0].air_voids + 0.02);
}

TEST(AirVoids, ParticlesCutByTheBoundsCountWithTheirInsidePart) {
  const SpecimenBounds bounds = cylinder(100.0, 50.0, 5.0);  // z from 5 to 55 mm
  const double R = 4.0 * mm;
  const double V = sphereVolume(R);
  const std::vector<SphereParticle> spheres{
      {Vec3(0.0, 0.0, 70.0) * mm, R},    // wholly above the top: ignored
      {Vec3(10.0, 0.0, 55.0) * mm, R},   // centred on the top: half inside
      {Vec3(0.0, 50.0, 30.0) * mm, R},   // centred on the wall
      {Vec3(-20.0, 0.0, 30.0) * mm, R},  // inside
  };
  const AirVoidDistribution d = airVoidDistribution(spheres, bounds, {});
  EXPECT_EQ(d.particles_outside, 1u);
  EXPECT_EQ(d.particles_partly_outside, 2u);
  EXPECT_EQ(d.particles_inside, 1u);
  const double onWall = reference::sphereInCylinder(R, 50.0 * mm, 50.0 * mm);
  EXPECT_NEAR(d.coarse_volume_m3, V / 2.0 + onWall + V, 1e-9 * V);
  EXPECT_NEAR(d.volume_outside_m3, V + V / 2.0 + (V - onWall), 1e-9 * V);
  EXPECT_NEAR(d.layers.back().coarse_volume_m3, V / 2.0, 1e-12 * V);

  // A sphere centred on a bottom corner of a box has exactly 1/8 of its volume inside, all in the
  // outermost region (a 1 mm sphere stays outside the next rectangle, 27.4 × 18.3 mm half-sizes).
  const double r = 1.0 * mm;
  const AirVoidDistribution corner =
      airVoidDistribution({{Vec3(30.0, 20.0, 0.0) * mm, r}}, box(60.0, 40.0, 50.0), {});
  EXPECT_NEAR(corner.coarse_volume_m3, sphereVolume(r) / 8.0, 1e-10 * sphereVolume(r));
  EXPECT_NEAR(corner.regions.back().coarse_volume_m3, sphereVolume(r) / 8.0,
              1e-10 * sphereVolume(r));
  EXPECT_NEAR(corner.layers.front().coarse_volume_m3, sphereVolume(r) / 8.0,
              1e-10 * sphereVolume(r));
}

TEST(AirVoids, MixRatiosFollowEquation4_1) {
  // Eq. 4-1 itself is tested in test_mix_volumetrics; here the analysis applies it per piece.
  AirVoidParameters mix;
  mix.ratios = {0.25, 0.2091};
  const AirVoidDistribution d =
      airVoidDistribution(lattice(30.0, 20.0, false), box(60.0, 60.0, 20.0), mix);
  const double phi = 4.0 / 3.0 * kPi * std::pow(0.95, 3) / 8.0;
  EXPECT_NEAR(d.air_voids, 1.0 - phi * (1.0 + 0.25 + 0.2091), 1e-12);
  EXPECT_NEAR(d.layers[3].air_voids, 1.0 - phi * (1.0 + 0.25 + 0.2091), 1e-12);
}

TEST(HeterogeneityIndex, Equation7_1) {
  // V = {1, 2, 3}: V_avg = 2, mean |V − V_avg| = 2/3, HI = 1/3.
  EXPECT_NEAR(heterogeneityIndex({1.0, 2.0, 3.0}), 1.0 / 3.0, 1e-15);
  EXPECT_NEAR(heterogeneityIndex({0.05, 0.05, 0.05}), 0.0, 1e-15);  // rounding of the mean
  EXPECT_TRUE(std::isnan(heterogeneityIndex({})));
}

TEST(AirVoids, BadParametersNameTheKey) {
  AirVoidParameters noLayers;
  noLayers.layers = 0;
  EXPECT_THROW(airVoidDistribution({}, cylinder(150.0, 100.0), noLayers), InputError);
  try {
    checkSpecimenBounds(cylinder(0.0, 100.0), "cli");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.context().key, "diameter_mm");
  }
}

}  // namespace
}  // namespace hmadem::analysis
