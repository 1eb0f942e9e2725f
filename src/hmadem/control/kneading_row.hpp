#pragma once
// KneadingRow: the row of vertical steel plates (3/4 in = 19.05 mm wide) resting on the mix in the
// APA linear kneading compactor (chapter 6 of the founding document). The wheel loads one plate
// at a time (WheelSchedule): as in the document (figure 6.6), the plate under the wheel applies
// the wheel load to the mix and the others none, here their own weight (a rest load, 0 to
// reproduce the document exactly). Each plate is force-controlled by the servo rule of appendix C
// (ServoPlate) toward its load of the instant. Force control, not a free rigid plate: free plates
// of true mass, suddenly unloaded, are thrown up by the mix's elastic rebound and come down on it
// again at the next pass (tried: they flew 0.1-0.5 m); a force-controlled plate transmits the
// load whatever its mass and density scale.
//
// A plate is a solid steel block, not a sheet: besides its loaded bottom face (walls[face]) it may
// have vertical side faces (walls[sides]) that move with it, so a particle next to a lowered plate
// is pushed sideways instead of slipping over it.

#include <cstddef>
#include <vector>

#include "hmadem/control/apa_wheel.hpp"
#include "hmadem/core/state_archive.hpp"
#include "hmadem/engine/scene.hpp"

namespace hmadem::control {

struct KneadingPlate {
  std::size_t face = 0;            // the bottom face pushing on the mix (normal −z)
  std::vector<std::size_t> sides;  // side faces moving with it (may be empty)
};

struct KneadingRowParameters {
  double wheelLoad_N = 1143.0;    // 600 kPa on a 19.05 × 100 mm plate; APA maximum 1178 N
  double restLoad_N = 0.0;        // load of a plate the wheel is not over (its weight)
  double seatLoad_N = 0.0;        // load of every plate before the wheel starts (seating)
  double plateArea_m2 = 0.0;      // bottom face area, > 0
  double gain = 0.5;              // servo gain (ServoPlateParameters::gain)
  double maxSpeed_mm_s = 2000.0;  // servo speed cap
  // Stiffness of the stiffest single contact a plate can meet (N/m; 0: none given). A plate
  // touching nothing approaches at most so fast that one step's overlap on such a contact makes
  // gain × its target load: at the full speed cap a lightly loaded plate would overshoot its
  // rest load on touching, rebound and chatter.
  double contactStiffness_N_per_m = 0.0;
  // Where the row lies along x (m): plate i spans rowStart + i·plateWidth … + plateWidth. Used to
  // find each plate's contacts in one pass over the particles (0 width: every plate scans all).
  double rowStart_m = 0.0;
  double plateWidth_m = 0.0;
  WheelSchedule wheel;
};

class KneadingRow {
 public:
  KneadingRow(std::vector<KneadingPlate> plates, KneadingRowParameters parameters);

  // A wall driver: each plate's servo toward its load of this instant; sides follow the face.
  void operator()(Scene& scene) const;

  // Downward load on plate `plate` at `time_s` (N): the wheel load if the wheel is over it, the
  // rest load otherwise, the seating load before the wheel starts.
  double targetLoad_N(int plate, double time_s) const;
  // Vertical load the particles put on plate `plate` in the last step (N).
  double load_N(const Scene& scene, int plate) const;
  // Height of the plate's bottom face (m).
  double height_m(const Scene& scene, int plate) const;
  int plateCount() const { return static_cast<int>(plates_.size()); }
  const KneadingRowParameters& parameters() const { return parameters_; }
  // Saves or restores the plates and parameters (a checkpoint; core/state_archive.hpp).
  void persist(StateArchive& archive) {
    archive.each(plates_, [](StateArchive& a, KneadingPlate& plate) {
      a.value(plate.face);
      a.array(plate.sides);
    });
    archive.value(parameters_);
  }

 private:
  // Σ k of the particles touching each plate's face now (N/m).
  std::vector<double> contactStiffness(const Scene& scene) const;

  std::vector<KneadingPlate> plates_;
  KneadingRowParameters parameters_;
};

}  // namespace hmadem::control
