#pragma once
// Volume, centroid and inertia tensor of the UNION of overlapping spheres (a clump), not the sum
// of its spheres: where two members overlap the lens is counted once. Integration is
// deterministic (no Monte Carlo): along z every line through the union is a set of intervals,
// merged and integrated exactly (∫1, ∫z, ∫z² in closed form); over (x, y) a midpoint rule on a
// square grid. The silhouettes make the (x, y) integrand non-smooth, so the error falls as
// about h^1.5: with the default 400 cells across the largest extent the relative error of volume
// and inertia is below 1e-4 (test_motion_clump_mass_properties checks it against the closed form
// of two overlapping spheres).

#include <vector>

#include "hmadem/core/types.hpp"

namespace hmadem {

struct SphereUnionMass {
  double volume = 0.0;           // m³ (in the units of the input)
  Vec3 centroid = Vec3::Zero();  // centre of mass at uniform density
  Mat3 inertia = Mat3::Zero();   // per unit density, about the centroid: ∫(r²𝟙 − r rᵀ) dV
};

struct SphereUnionSettings {
  int cellsAcross = 400;  // quadrature cells along the largest (x, y) extent of the union
};

SphereUnionMass sphereUnionMass(const std::vector<Vec3>& centres, const std::vector<double>& radii,
                                SphereUnionSettings settings = {});

// Principal moments (ascending) and the rotation whose columns are the principal axes (a proper
// rotation, det = +1): inertia = axes · diag(moments) · axesᵀ.
struct PrincipalAxes {
  Vec3 moments = Vec3::Zero();
  Mat3 axes = Mat3::Identity();
};
PrincipalAxes principalAxes(const Mat3& inertia);

}  // namespace hmadem
