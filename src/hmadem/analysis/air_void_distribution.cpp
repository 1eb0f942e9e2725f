#include "hmadem/analysis/air_void_distribution.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "hmadem/analysis/heterogeneity_index.hpp"
#include "hmadem/core/error.hpp"

namespace hmadem::analysis {
namespace {

// The boundary of region k (k = 1..K): the disc or rectangle enclosing regions 0..k−1, of area
// k/K of the section, so every region has the same area.
struct RegionBoundaries {
  const SpecimenBounds& bounds;
  int count;

  double scale(int k) const { return std::sqrt(static_cast<double>(k) / count); }
  double halfX(int k) const {
    return scale(k) * 0.5 *
           (bounds.shape == SpecimenShape::cylinder ? bounds.diameter_m : bounds.length_m);
  }
  double halfY(int k) const {
    return scale(k) * 0.5 *
           (bounds.shape == SpecimenShape::cylinder ? bounds.diameter_m : bounds.width_m);
  }
  // Volume of the particle inside boundary k between z_lo and z_hi.
  double inside(const SphereParticle& p, int k, double z_lo, double z_hi,
                const QuadratureOptions& options, double& error) const {
    double pieceError = 0.0;
    double volume = 0.0;
    if (bounds.shape == SpecimenShape::cylinder) {
      volume = sphereCylinderSlabVolume(p.centre_m, p.radius_m, halfX(k), z_lo, z_hi, options,
                                        &pieceError);
    } else {
      const Rectangle section{-halfX(k), halfX(k), -halfY(k), halfY(k)};
      volume = sphereBoxVolume(p.centre_m, p.radius_m, section, z_lo, z_hi, options, &pieceError);
    }
    error += pieceError;
    return volume;
  }
};

void requireAtLeastOne(int value, const std::string& key, const std::string& source) {
  if (value < 1) {
    throw InputError({source, key, std::nullopt, ">= 1"}, "is " + std::to_string(value));
  }
}

void requireNonNegative(double value, const std::string& key, const std::string& source) {
  if (!(value >= 0.0)) {
    throw InputError({source, key, std::nullopt, ">= 0"}, "is " + std::to_string(value));
  }
}

void finishPieces(std::vector<AirVoidPiece>& pieces, const AirVoidParameters& parameters) {
  for (AirVoidPiece& piece : pieces) {
    piece.air_voids =
        mix::airVoidsFraction(piece.coarse_volume_m3 / piece.volume_m3, parameters.ratios);
  }
}

std::vector<double> airVoidsOf(const std::vector<AirVoidPiece>& pieces) {
  std::vector<double> values;
  for (const AirVoidPiece& piece : pieces) values.push_back(piece.air_voids);
  return values;
}

}  // namespace

void checkAirVoidParameters(const AirVoidParameters& parameters, const std::string& source) {
  requireAtLeastOne(parameters.layers, "layers", source);
  requireAtLeastOne(parameters.regions, "regions", source);
  requireNonNegative(parameters.ratios.fine_to_coarse, "fine_to_coarse", source);
  requireNonNegative(parameters.ratios.binder_to_coarse, "binder_to_coarse", source);
}

AirVoidPieces airVoidPieces(const SpecimenBounds& bounds, int layers, int regions) {
  checkSpecimenBounds(bounds, "");
  requireAtLeastOne(layers, "layers", "");
  requireAtLeastOne(regions, "regions", "");
  const RegionBoundaries boundaries{bounds, regions};
  const double bottom = bounds.bottom_m;
  const double thickness = bounds.height_m / layers;
  AirVoidPieces pieces;
  pieces.layers.resize(static_cast<std::size_t>(layers));
  for (int i = 0; i < layers; ++i) {
    AirVoidPiece& layer = pieces.layers[static_cast<std::size_t>(i)];
    layer.lower_m = bottom + i * thickness;
    layer.upper_m = i + 1 == layers ? bounds.top_m() : bottom + (i + 1) * thickness;
    layer.volume_m3 = bounds.sectionArea_m2() * (layer.upper_m - layer.lower_m);
  }
  pieces.regions.resize(static_cast<std::size_t>(regions));
  for (int k = 0; k < regions; ++k) {
    AirVoidPiece& region = pieces.regions[static_cast<std::size_t>(k)];
    region.lower_m = boundaries.halfX(k);
    region.upper_m = boundaries.halfX(k + 1);
    region.lower_y_m = boundaries.halfY(k);
    region.upper_y_m = boundaries.halfY(k + 1);
    region.volume_m3 = bounds.volume_m3() / regions;
  }
  return pieces;
}

AirVoidDistribution airVoidDistribution(const std::vector<SphereParticle>& particles,
                                        const SpecimenBounds& bounds,
                                        const AirVoidParameters& parameters) {
  checkSpecimenBounds(bounds, "");
  checkAirVoidParameters(parameters, "");
  const int layerCount = parameters.layers;
  const int regionCount = parameters.regions;
  const RegionBoundaries boundaries{bounds, regionCount};
  const double bottom = bounds.bottom_m;
  const double top = bounds.top_m();
  const double thickness = bounds.height_m / layerCount;

  AirVoidDistribution result;
  result.volume_m3 = bounds.volume_m3();
  result.particles = particles.size();
  AirVoidPieces pieces = airVoidPieces(bounds, layerCount, regionCount);
  result.layers = std::move(pieces.layers);
  result.regions = std::move(pieces.regions);

  const QuadratureOptions& options = parameters.quadrature;
  double error = 0.0;
  for (const SphereParticle& p : particles) {
    const double z = p.centre_m.z();
    const double r = p.radius_m;
    // Regions: the volume inside boundary k, differenced; the outermost boundary is the mold.
    double insideInner = 0.0;
    for (int k = 1; k <= regionCount; ++k) {
      const double insideOuter = boundaries.inside(p, k, bottom, top, options, error);
      result.regions[static_cast<std::size_t>(k - 1)].coarse_volume_m3 += insideOuter - insideInner;
      insideInner = insideOuter;
    }
    const double inside = insideInner;
    // Layers: only those the sphere's height range reaches, clipped by the mold wall.
    const int first =
        std::clamp(static_cast<int>(std::floor((z - r - bottom) / thickness)), 0, layerCount - 1);
    const int last =
        std::clamp(static_cast<int>(std::floor((z + r - bottom) / thickness)), 0, layerCount - 1);
    for (int i = first; i <= last; ++i) {
      AirVoidPiece& layer = result.layers[static_cast<std::size_t>(i)];
      layer.coarse_volume_m3 +=
          boundaries.inside(p, regionCount, layer.lower_m, layer.upper_m, options, error);
    }
    result.coarse_volume_m3 += inside;
    const double whole = sphereVolume(r);
    const bool withinHeight = z - r >= bottom && z + r <= top;
    const bool withinWall =
        bounds.shape == SpecimenShape::cylinder
            ? std::hypot(p.centre_m.x(), p.centre_m.y()) + r <= boundaries.halfX(regionCount)
            : std::abs(p.centre_m.x()) + r <= boundaries.halfX(regionCount) &&
                  std::abs(p.centre_m.y()) + r <= boundaries.halfY(regionCount);
    if (withinHeight && withinWall) {
      ++result.particles_inside;
    } else if (inside > 0.0) {
      ++result.particles_partly_outside;
      result.volume_outside_m3 += whole - inside;
    } else {
      ++result.particles_outside;
      result.volume_outside_m3 += whole;
    }
  }
  result.quadrature_error_m3 = error;
  result.coarse_fraction = result.coarse_volume_m3 / result.volume_m3;
  result.air_voids = mix::airVoidsFraction(result.coarse_fraction, parameters.ratios);
  finishPieces(result.layers, parameters);
  finishPieces(result.regions, parameters);
  result.hi_vertical = heterogeneityIndex(airVoidsOf(result.layers));
  result.hi_lateral = heterogeneityIndex(airVoidsOf(result.regions));
  return result;
}

}  // namespace hmadem::analysis
