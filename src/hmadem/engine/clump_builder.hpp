#pragma once
// Scene edits that turn spheres into clumps of a template (geometry/clump_shape.hpp), sized by
// the equivalent diameter so that the mass of every gradation band is kept (section 4.5.4 of the
// founding document).

#include <cstdint>
#include <random>

#include "hmadem/engine/scene.hpp"
#include "hmadem/geometry/clump_shape.hpp"

namespace hmadem {

// Adds a clump at rest with its centre of mass at `centre`; returns the body index.
std::size_t addClump(Scene& scene, const ClumpShape& shape, const Vec3& centre,
                     double equivalentDiameter_m, double density_kg_m3, const Quat& orientation);

// Replaces free sphere i by a clump with D_e = its diameter, the same mass and velocity, centred
// where the sphere was. The first member keeps index i, the others are appended. Returns the body.
std::size_t replaceSphereByClump(Scene& scene, std::size_t i, const ClumpShape& shape,
                                 const Quat& orientation);

// A uniformly distributed random orientation (Shoemake 1992, uniform unit quaternion).
Quat randomOrientation(std::mt19937_64& rng);

// Replaces each free sphere with probability `share` by a clump of `shape` in a random
// orientation; spheres are visited in index order with one seeded generator (reproducible).
// Returns the number of spheres replaced.
std::size_t replaceSpheresByClumps(Scene& scene, const ClumpShape& shape, double share,
                                   std::uint64_t seed);

}  // namespace hmadem
