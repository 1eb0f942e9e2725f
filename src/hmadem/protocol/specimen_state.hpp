#pragma once
// What a laboratory reads off a specimen in the mold: its height and the air voids that height
// implies. Without a mix the air voids are 1 − solid fraction of the simulated particles (the
// ratios of fine aggregate and binder to coarse aggregate at 0); with a mix they follow eq. 4-1
// (mix/volumetrics.hpp).

#include "hmadem/engine/scene.hpp"
#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::protocol {

// Highest particle top above the mold bottom (m): the height of a loose, unconfined packing.
double packingTop(const Particles& particles, double bottom_m);
// Solid volume of the simulated particles (m³): each free sphere's volume plus each clump's body
// volume (the union of its members, π D_e³/6), so that the lens where two members of a clump
// overlap counts once. Contact overlaps between separate particles still count twice, as in the
// founding document.
double solidVolume_m3(const Scene& scene);
// The share of particle p's sphere volume that is solid: 1 for a free sphere; for a member of a
// clump, the body's volume over the sum of its members' sphere volumes (< 1 where they overlap).
// Weighting each member's part of a slab by it counts the clump as its body's volume.
double solidShare(const Scene& scene, std::size_t p);
// Air voids (%) of a specimen of cross-section `area_m2` and height `height_m` (eq. 4-1).
double airVoidsPct(double solidVolume_m3, double area_m2, double height_m,
                   const mix::VolumeRatios& ratios);

}  // namespace hmadem::protocol
