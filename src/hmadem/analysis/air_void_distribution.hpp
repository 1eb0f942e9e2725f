#pragma once
// Air voids of a virtual specimen in M horizontal layers of equal thickness and K concentric
// regions of equal cross-section area (chapter 7 of the founding document): rings of radii
// r_k = R·sqrt(k/K) in a cylinder, nested rectangles with half-sizes (L/2, W/2)·sqrt(k/K) in a box.
// Each particle contributes its exact volume inside each piece (sphere_volumes.hpp), never a
// count of centres.
//
// Particles partly outside the specimen bounds (the mold interior between bottom and top) count
// with the part inside only; the part outside is reported, not counted. Particles wholly outside
// contribute nothing. Spheres are summed as they are: overlaps between spheres (contact overlaps,
// or the members of one clump) count twice.
//
// The simulated particles are the coarse aggregate. Air voids follow eq. 4-1 (mix/volumetrics.hpp),
// V_v = 1 − V_CA − V_FA − V_binder with V_FA = r_fa·V_CA and V_binder = r_b·V_CA (the fine
// aggregate and binder fill the voids in proportion to the mix design); with r_fa = r_b = 0 they
// are one minus the solid fraction.

#include <cstddef>
#include <string>
#include <vector>

#include "hmadem/analysis/specimen_bounds.hpp"
#include "hmadem/analysis/sphere_volumes.hpp"
#include "hmadem/core/types.hpp"
#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::analysis {

struct SphereParticle {
  Vec3 centre_m = Vec3::Zero();
  double radius_m = 0.0;
};

struct AirVoidParameters {
  int layers = 10;           // horizontal layers of equal thickness (chapter 7: 10)
  int regions = 6;           // concentric regions of equal area (chapter 7: 6)
  mix::VolumeRatios ratios;  // r_fa = V_FA / V_CA and r_b = V_binder / V_CA (eq. 4-1)
  QuadratureOptions quadrature;
};

// One layer or region. A layer spans z in [lower_m, upper_m]. A cylinder region spans radii
// [lower_m, upper_m]; a box region lies between two nested rectangles whose half-lengths along x
// are [lower_m, upper_m] and half-widths along y are [lower_y_m, upper_y_m].
struct AirVoidPiece {
  double lower_m = 0.0;
  double upper_m = 0.0;
  double lower_y_m = 0.0;
  double upper_y_m = 0.0;
  double volume_m3 = 0.0;         // volume of the piece
  double coarse_volume_m3 = 0.0;  // particle volume inside it
  double air_voids = 0.0;         // fraction (eq. 4-1)
};

struct AirVoidDistribution {
  double volume_m3 = 0.0;
  double coarse_volume_m3 = 0.0;  // particle volume inside the bounds (sum over regions)
  double coarse_fraction = 0.0;
  double air_voids = 0.0;             // fraction (eq. 4-1)
  std::vector<AirVoidPiece> layers;   // bottom first
  std::vector<AirVoidPiece> regions;  // centre first
  double hi_vertical = 0.0;           // eq. 7.1 over the layers
  double hi_lateral = 0.0;            // eq. 7.1 over the regions
  std::size_t particles = 0;
  std::size_t particles_inside = 0;          // wholly inside the bounds
  std::size_t particles_partly_outside = 0;  // cut by the bounds: only their inside part counts
  std::size_t particles_outside = 0;         // wholly outside: ignored
  double volume_outside_m3 = 0.0;            // particle volume outside the bounds, not counted
  double quadrature_error_m3 = 0.0;          // sum of the quadrature's error estimates
};

// The layers and regions alone (bounds and volumes; no particle volumes, no air voids): M layers of
// equal thickness bottom to top, K regions of equal area centre to wall (boundary k at
// sqrt(k/K) of the radius or half-sizes). What airVoidDistribution measures in, and what
// hmadem.voids_geometry gives Python.
struct AirVoidPieces {
  std::vector<AirVoidPiece> layers;   // bottom first
  std::vector<AirVoidPiece> regions;  // centre first
};
AirVoidPieces airVoidPieces(const SpecimenBounds& bounds, int layers, int regions);

// Throws InputError naming the key ("layers", "regions", "fine_to_coarse", "binder_to_coarse").
void checkAirVoidParameters(const AirVoidParameters& parameters, const std::string& source);

AirVoidDistribution airVoidDistribution(const std::vector<SphereParticle>& particles,
                                        const SpecimenBounds& bounds,
                                        const AirVoidParameters& parameters);

}  // namespace hmadem::analysis
