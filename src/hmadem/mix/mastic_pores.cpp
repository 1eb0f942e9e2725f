#include "hmadem/mix/mastic_pores.hpp"

#include <algorithm>

namespace hmadem::mix {
namespace {

constexpr double kPa_per_GPa = 1e9;

double masticVolume(const MasticPores& pores, double coarseVolume) {
  return coarseVolume * (pores.ratios.fine_to_coarse + pores.ratios.binder_to_coarse);
}

// V_pores = (1 − V_v,floor)·V − V_CA: the room between the stones the mastic may fill.
double poreVolume(const MasticPores& pores, double coarseVolume, double specimenVolume) {
  return (1.0 - 0.01 * pores.floorAirVoids_pct) * specimenVolume - coarseVolume;
}

// V_mastic − V_pores: the mastic the pores cannot take (< 0 while they can).
double excessMastic(const MasticPores& pores, double coarseVolume, double specimenVolume) {
  return masticVolume(pores, coarseVolume) - poreVolume(pores, coarseVolume, specimenVolume);
}

}  // namespace

double masticPorePressure_Pa(const MasticPores& pores, double coarseVolume, double specimenVolume) {
  const double mastic = masticVolume(pores, coarseVolume);
  if (!(mastic > 0.0)) return 0.0;
  const double excess = excessMastic(pores, coarseVolume, specimenVolume);
  return pores.bulkModulus_GPa * kPa_per_GPa * std::max(0.0, excess) / mastic;
}

double masticPoreStiffness_Pa_per_m3(const MasticPores& pores, double coarseVolume,
                                     double specimenVolume) {
  const double mastic = masticVolume(pores, coarseVolume);
  if (!(mastic > 0.0) || !(excessMastic(pores, coarseVolume, specimenVolume) > 0.0)) return 0.0;
  return pores.bulkModulus_GPa * kPa_per_GPa * (1.0 - 0.01 * pores.floorAirVoids_pct) / mastic;
}

double masticCompressionAllowance_pct(const MasticPores& pores) {
  constexpr double kLargestPorePressure_Pa = 1e6;
  return 100.0 * kLargestPorePressure_Pa / (pores.bulkModulus_GPa * kPa_per_GPa);
}

double poreAirShare(const MasticPores& pores, double coarseVolume, double specimenVolume) {
  const double room = poreVolume(pores, coarseVolume, specimenVolume);
  if (!(room > 0.0)) return 0.0;
  return std::clamp(-excessMastic(pores, coarseVolume, specimenVolume) / room, 0.0, 1.0);
}

}  // namespace hmadem::mix
