#pragma once
// The mastic fills the pores: the volume limit of eq. 4-1. Fine aggregate and binder (the mastic)
// fill the voids between the coarse stones; once a specimen is squeezed to the air voids the mastic
// cannot give up (V_v at its floor), the mastic itself is compressed and its pressure u carries the
// load. By Terzaghi's effective stress σ = σ' + u a platen then feels the stones' contacts (σ')
// plus u, and a servo holding σ unloads the stones: the compaction stops where the mastic is full,
// at any rate of loading. The mastic's own compressibility K gives u:
//   V_pores = (1 − V_v,floor)·V − V_CA,  V_mastic = V_CA·(V_FA/V_CA + V_be/V_CA)       (eq. 4-1)
//   u = K · max(0, V_mastic − V_pores) / V_mastic
// It is a mean-field pressure (one u for the specimen, uniform on its boundary, so it pushes no
// stone on its own): what a laboratory specimen at its refusal density does, not how the mastic
// flows between the stones on the way there.

#include "hmadem/mix/volumetrics.hpp"

namespace hmadem::mix {

struct MasticPores {
  VolumeRatios ratios;             // eq. 4-1: V_FA/V_CA and V_be/V_CA; both 0: no mastic, no u
  double floorAirVoids_pct = 0.0;  // V_v,floor: air the mastic cannot fill (trapped), % of V
  double bulkModulus_GPa = 2.0;    // K of the mastic (bitumen about 1–3 GPa)
};

// The mastic's pressure u (Pa) in a specimen of volume `specimenVolume` holding coarse stones of
// solid volume `coarseVolume` (m³); 0 while the pores hold the mastic.
double masticPorePressure_Pa(const MasticPores& pores, double coarseVolume_m3,
                             double specimenVolume_m3);

// −du/dV (Pa/m³): how fast the pressure rises as the specimen shrinks, for a servo's stiffness;
// 0 while u = 0.
double masticPoreStiffness_Pa_per_m3(const MasticPores& pores, double coarseVolume_m3,
                                     double specimenVolume_m3);

// How far below the floor eq. 4-1's air voids may go by the mastic's own compression alone
// (points): at a pore pressure of 1 MPa (above any compactor's static pressure; SGC 600 kPa) the
// mastic shrinks by 1 MPa / K, at most that share of the specimen. 0.05 points at K = 2 GPa.
double masticCompressionAllowance_pct(const MasticPores& pores);

// The share of the pores (V_pores above) that is still air, V_air/V_pores = max(0, V_pores −
// V_mastic)/V_pores, in [0, 1]: where the mastic squeezed from between two stones can still go
// (the film's outflow, CoatedStoneLaw's slip compaction with an air exponent). 1 − the VFA of the
// coarse skeleton's pores; 0 once the mastic fills them (where u starts) or when there are none.
double poreAirShare(const MasticPores& pores, double coarseVolume_m3, double specimenVolume_m3);

}  // namespace hmadem::mix
