#pragma once
// The force and integration phases of a step on several threads in one OpenMP region (issue 16:
// one region a step instead of one a kernel). The threads share the pair kernel and the wall
// kernel without a barrier between them, meet once, then each gathers and integrates its static
// share of the particles in one pass (the gather's sums, then the leapfrog of that particle),
// while one of them adds the walls' loads. Every operation is the one the separate kernels do,
// in the same order per particle, so the bits are those of any thread count.

#include <vector>

#include "hmadem/contact/pair_contacts.hpp"
#include "hmadem/contact/wall_contacts.hpp"
#include "hmadem/engine/scene.hpp"

namespace hmadem {

// Pair and wall forces, wall loads, gather and leapfrog of the scene's free spheres (clump bodies
// are left to integrateClumps). Returns the largest squared displacement from `reference` of the
// particles it moved (0 without a reference), as integrateLeapfrog does.
double parallelForcesAndMotion(Scene& scene, PairContacts& pairs, WallContacts& walls,
                               const std::vector<Vec3>* reference);

}  // namespace hmadem
