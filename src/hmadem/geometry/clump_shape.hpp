#pragma once
// Clump templates: a rigid group of overlapping spheres, normalised to an equivalent diameter
// D_e = (6V/π)^(1/3) = 1 of the union (section 4.5.4 of the founding document), so that a
// gradation band filled with clumps of diameter D_e keeps the mass it would have with spheres of
// diameter D_e. Member offsets are stored in the principal frame of the union; the principal
// inertia is per unit density at D_e = 1 (scale by ρ D_e⁵).

#include <string>
#include <vector>

#include "hmadem/core/types.hpp"
#include "hmadem/geometry/sphere_union_mass.hpp"

namespace hmadem {

struct ClumpShape {
  std::string name;
  std::vector<Vec3> offset;              // member centres − centroid, principal frame, D_e = 1
  std::vector<double> radius;            // member radii, D_e = 1
  Vec3 principalInertia = Vec3::Zero();  // ∫(r²𝟙 − r rᵀ) dV of the union, ascending, D_e = 1

  std::size_t members() const { return offset.size(); }
  // Length over width of the union along its principal axes (largest extent / smallest).
  double aspectRatio() const;
};

// A template from any spheres (e.g. a scanned aggregate): union mass properties, centred on the
// centroid, rotated to principal axes and scaled to D_e = 1.
ClumpShape makeClumpShape(std::string name, const std::vector<Vec3>& centres,
                          const std::vector<double>& radii, SphereUnionSettings settings = {});

// Figure 4.10 of the founding document: equal spheres along one axis with length/width equal to
// aspectRatio (2 for 2:1, 3 for 3:1). spheres = 0 picks 2·aspect − 1 spheres, one radius apart,
// so the outline has shallow necks; spheres = aspect gives touching spheres.
ClumpShape elongatedClumpShape(double aspectRatio, int spheres = 0);

}  // namespace hmadem
