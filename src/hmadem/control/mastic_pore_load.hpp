#pragma once
// The mastic's pore pressure on a platen or compaction head (mix/mastic_pores.hpp): the specimen
// under the plate is area × (plate height − base) and holds coarse stones of solid volume
// coarseVolume_m3; once its mastic fills the pores, u·A pushes the plate up beside the stones'
// contacts (Terzaghi's effective stress). ServoPlate adds it to the load it feels. A dynamic head
// (ForcedPlate) would ride on it as on an undamped spring: it needs the mastic's damping first
// (docs/validation/sgc.md, "The mastic fills the pores").

#include <cstddef>

#include "hmadem/engine/scene.hpp"
#include "hmadem/geometry/wall.hpp"
#include "hmadem/mix/mastic_pores.hpp"

namespace hmadem::control {

struct MasticPoreLoad {
  mix::MasticPores pores;
  double coarseVolume_m3 = 0.0;  // V_CA of the specimen; 0: no pore pressure
  double area_m2 = 0.0;          // the plate's loaded area
  double base_m = 0.0;           // height of the specimen's base

  // u (Pa), u·A (N, upward on the plate) and d(u·A)/dh = A²·(−du/dV) (N/m) at the plate's pose.
  double pressure_Pa(const Wall& plate) const;
  double force_N(const Wall& plate) const { return pressure_Pa(plate) * area_m2; }
  double stiffness_N_per_m(const Wall& plate) const;
  // The share of the pores under the plate still air (mix::poreAirShare); 1 without pores.
  double airShare(const Wall& plate) const;
};

// A wall driver for a film whose slip compaction flows into the air voids (CoatedStoneLaw's
// `slip_compaction_air_exponent`): each step, before the forces, it hands the particle and wall
// laws the air share of the pores under the plate `wall`. Without it (the SGC adds it for the
// gyrations only) such a film does not compact by slip.
struct FilmOutflow {
  MasticPoreLoad load;  // with its area and base (the servo's)
  std::size_t wall = 0;
  void operator()(Scene& scene) const;
};

}  // namespace hmadem::control
