#pragma once
// What a laboratory reads off a specimen in the mold: its height and the air voids that height
// implies. Without a mix the air voids are 1 − solid fraction of the simulated particles (the
// ratios of fine aggregate and binder to coarse aggregate at 0); with a mix they follow eq. 4-1.

#include "hmadem/engine/scene.hpp"

namespace hmadem::protocol {

struct VoidsRatios {
  double fineToCoarse = 0.0;    // V_FA / V_CA
  double binderToCoarse = 0.0;  // V_binder / V_CA
};

// Highest particle top above the mold bottom (m): the height of a loose, unconfined packing.
double packingTop(const Particles& particles, double bottom_m);
double totalParticleVolume(const Particles& particles);
// Air voids (%) of a specimen of cross-section `area_m2` and height `height_m` (eq. 4-1).
double airVoidsPct(double particleVolume_m3, double area_m2, double height_m, VoidsRatios ratios);

}  // namespace hmadem::protocol
