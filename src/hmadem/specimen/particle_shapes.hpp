#pragma once
// Grain shape of a scenario (section 4.5.4 of the founding document): spheres, or a share of the
// grains as rigid clumps — the elongated 2:1 and 3:1 templates of figure 4.10 or a template
// from a CSV file — each with the equivalent diameter of the sphere it replaces, so every
// gradation band keeps its mass. The share applies alike in every band (each grain is drawn with
// the scenario seed).
//   [particles] shape = "sphere" | "elongated-2" | "elongated-3" | "file"
//               shape_file = "grain.csv"   (x,y,z,r; for shape = "file", relative to the scenario)
//               shape_share = 1.0          (fraction of grains with the shape)

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hmadem/engine/scene.hpp"
#include "hmadem/geometry/clump_shape.hpp"
#include "hmadem/io/scenario_reader.hpp"

namespace hmadem::specimen {

struct ShapeDefinition {
  std::optional<ClumpShape> clump;  // empty: all spheres
  double share = 1.0;               // fraction of grains that are clumps
};

ShapeDefinition readShape(io::ScenarioReader& reader);

// Which grains become clumps and how much room they need while placed as spheres.
struct ShapePlan {
  std::vector<std::uint8_t> clumped;  // per grain
  double boundingFactor = 1.0;        // clump bounding radius over D_e / 2
  // Radii to place: a clumped grain takes its bounding sphere so that no two clumps overlap.
  std::vector<double> placementRadii(const std::vector<double>& radii) const;
};

ShapePlan planShapes(const ShapeDefinition& shape, std::size_t grains, std::uint64_t seed);

// Replaces the planned spheres (by index, before any other particle is added) by clumps in
// random orientations drawn from the seed.
void applyShapes(Scene& scene, const ShapeDefinition& shape, const ShapePlan& plan,
                 std::uint64_t seed);

}  // namespace hmadem::specimen
