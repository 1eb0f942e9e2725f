#include "hmadem/control/mastic_pore_load.hpp"

#include <algorithm>

namespace hmadem::control {
namespace {

double specimenVolume_m3(const Wall& plate, const MasticPoreLoad& load) {
  return load.area_m2 * std::max(plate.pose.position.z() - load.base_m, 0.0);
}

}  // namespace

double MasticPoreLoad::pressure_Pa(const Wall& plate) const {
  if (!(coarseVolume_m3 > 0.0)) return 0.0;
  return mix::masticPorePressure_Pa(pores, coarseVolume_m3, specimenVolume_m3(plate, *this));
}

double MasticPoreLoad::stiffness_N_per_m(const Wall& plate) const {
  if (!(coarseVolume_m3 > 0.0)) return 0.0;
  return area_m2 * area_m2 *
         mix::masticPoreStiffness_Pa_per_m3(pores, coarseVolume_m3,
                                            specimenVolume_m3(plate, *this));
}

double MasticPoreLoad::airShare(const Wall& plate) const {
  if (!(coarseVolume_m3 > 0.0)) return 1.0;
  return mix::poreAirShare(pores, coarseVolume_m3, specimenVolume_m3(plate, *this));
}

void FilmOutflow::operator()(Scene& scene) const {
  const double share = load.airShare(scene.walls[wall]);
  for (ContactModel* law : {&scene.particleLaw, &scene.wallLaw}) {
    if (auto* coated = std::get_if<CoatedStoneLaw>(law)) coated->setPoreAirShare(share);
  }
}

}  // namespace hmadem::control
