#pragma once
// The DEM cycle of chapter 2 (figure 2.2 of the founding document), one readable function:
// drivers move walls → broad phase (only when the skin is used up) → narrow phase and contact
// laws → forces gathered per particle and on walls → gravity, external forces, local damping and
// leapfrog integration.

#include <cstdint>
#include <functional>
#include <vector>

#include "hmadem/contact/contact_kernels.hpp"
#include "hmadem/contact/pair_contacts.hpp"
#include "hmadem/contact/wall_contacts.hpp"
#include "hmadem/engine/scene.hpp"
#include "hmadem/engine/thread_governor.hpp"
#include "hmadem/neighbor/verlet_grid.hpp"

namespace hmadem {

class Simulation {
 public:
  // A wall driver sets wall velocities (and anything else it controls) before walls move.
  using WallDriver = std::function<void(Scene&)>;

  explicit Simulation(Scene scene, VerletGridSettings neighbor = {});

  void step();
  void run(std::uint64_t steps) {
    for (std::uint64_t s = 0; s < steps; ++s) step();
  }
  void addWallDriver(WallDriver driver) { drivers_.push_back(std::move(driver)); }

  Scene& scene() { return scene_; }
  const Scene& scene() const { return scene_; }
  const PairContacts& pairContacts() const { return pairs_; }
  const WallContacts& wallContacts() const { return wallContacts_; }
  const VerletGrid& neighborGrid() const { return grid_; }
  // Chooses each step between the caller's OpenMP thread count and one thread (on by default;
  // results are the same either way).
  ThreadGovernor& threadGovernor() { return threads_; }
  const ThreadGovernor& threadGovernor() const { return threads_; }

  // Saves or restores the state a step carries to the next (core/state_archive.hpp): the scene,
  // the neighbour list with its reference positions and travel bounds, the pair and wall contact
  // tables with their histories. Wall drivers are functions and are not saved: whoever added
  // them adds them again on a resume (protocol/stage.hpp, Stage::resume). Saving changes
  // nothing, so a checkpoint can be taken between any two steps without moving the run.
  void persist(StateArchive& archive);

  double kineticEnergy() const;
  // Throws InstabilityError when a position or velocity is not finite.
  void checkFinite() const;

 private:
  void driveWalls();
  bool updateNeighbours();  // true when it rebuilt the lists
  void computeContactForces();
  void applyContactForces();
  void integrate();
  void integrateBodies();  // the clumps, after their members' forces are summed

  Scene scene_;
  VerletGrid grid_;
  PairContacts pairs_;
  WallContacts wallContacts_;
  PairSums pairSums_ = PairSums::kGather;  // this step's (contact_kernels.hpp)
  std::vector<WallDriver> drivers_;
  ThreadGovernor threads_;
  std::vector<ParticlePair> pairScratch_;
  // Largest squared displacement since the last build, measured by the integration pass (free
  // spheres; with clumps the grid measures it): positions change only in integrate().
  double movedSquared_ = 0.0;
  double wallTravel_ = 0.0;  // bound on wall surface motion since the last neighbour build (m)
  std::vector<double> wallReach_;  // farthest particle from each wall's pose at the last build
};

}  // namespace hmadem
