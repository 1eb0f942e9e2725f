#pragma once
// Particles numbered along a space-filling curve, so that particles close in space lie close in
// memory: the pair kernel's gathers of x[j], v[j], ω[j] and the force gather then hit the cache
// (LIGGGHTS and LAMMPS sort atoms for the same reason; bench/RESULTS.md, "Z-order numbering of the
// generated specimen": −18 % a step at 20,000 spheres against the generator's order, −9 % at
// 5,000).
//
// The generator adds the spheres band by band (largest sieve first), at random places over the
// whole column, so without a renumbering a particle's neighbours are spread over all the arrays.
// buildScene renumbers the generated specimen once, before the first step: nothing has seen the
// particles' numbers yet, so a particle's index stays its identity for the whole run.

#include <cstddef>
#include <vector>

#include "hmadem/engine/scene.hpp"

namespace hmadem {

// The particles in the order of a Z-order (Morton) curve through their centres, on cells of the
// smallest diameter (21 bits an axis: 2·10⁶ cells, so 4.75 mm spheres fill 10 km): order[k] is
// the particle that becomes number k. Particles in one cell keep their relative order.
std::vector<std::size_t> zOrder(const Particles& particles);

// Renumbers the scene's particles: new particle k is old particle order[k] (a permutation of
// 0..n−1). Every per-particle array moves, and the bodies' member lists follow their members;
// bodies keep their numbers. Only before the first step: contact histories are not remapped.
void renumberParticles(Scene& scene, const std::vector<std::size_t>& order);

}  // namespace hmadem
