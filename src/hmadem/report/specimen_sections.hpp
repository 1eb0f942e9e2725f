#pragma once
// Pictures of a virtual specimen as a laboratory sees a sawn one: the spheres cut by a vertical
// plane through the mold axis (x–z) and by a horizontal plane at mid-height (x–y). A sphere of
// radius R whose centre lies a distance d from the plane shows as a circle of radius √(R² − d²);
// circles are coloured by the sphere's radius, so the coarse skeleton and the fines read apart.

#include <string>
#include <vector>

#include "hmadem/analysis/air_void_distribution.hpp"
#include "hmadem/analysis/specimen_bounds.hpp"

namespace hmadem::report {

enum class SectionPlane { vertical, horizontal };

// One circle of a section, in the plane's own coordinates (m).
struct SectionCircle {
  double u_m = 0.0;  // x for both planes
  double v_m = 0.0;  // z (vertical plane) or y (horizontal plane)
  double radius_m = 0.0;
  double sphereRadius_m = 0.0;  // what the colour shows
};

// The vertical plane is y = 0 (through the axis); the horizontal plane is z at mid-height of
// `bounds`. Spheres the plane misses are left out.
std::vector<SectionCircle> sectionCircles(const std::vector<analysis::SphereParticle>& particles,
                                          const analysis::SpecimenBounds& bounds,
                                          SectionPlane plane);

// An SVG picture of the section with the mold outline, a scale in mm and a colour key of the
// sphere radii.
std::string sectionSvg(const std::vector<analysis::SphereParticle>& particles,
                       const analysis::SpecimenBounds& bounds, SectionPlane plane);

}  // namespace hmadem::report
