#include "hmadem/engine/simulation.hpp"

#include <fmt/core.h>

#include <cmath>

#include "hmadem/contact/contact_kernels.hpp"
#include "hmadem/core/error.hpp"
#include "hmadem/engine/parallel_step.hpp"
#include "hmadem/engine/scene_state.hpp"
#include "hmadem/motion/clump_integrator.hpp"
#include "hmadem/motion/leapfrog.hpp"
#include "hmadem/neighbor/wall_candidates.hpp"

namespace hmadem {

Simulation::Simulation(Scene scene, VerletGridSettings neighbor)
    : scene_(std::move(scene)), grid_(neighbor) {}

void Simulation::step() {
  threads_.beginStep();
  driveWalls();
  const bool rebuilt = updateNeighbours();
  pairSums_ = pairSumsFor(pairs_.size());
  if (pairSums_ == PairSums::kGather) {  // several threads: one region for all of it
    movedSquared_ = parallelForcesAndMotion(scene_, pairs_, wallContacts_, &grid_.reference());
    integrateBodies();
  } else {
    computeContactForces();
    applyContactForces();
    integrate();
  }
  scene_.time += scene_.dt;
  ++scene_.step;
  threads_.endStep(rebuilt);
}

void Simulation::driveWalls() {
  for (const WallDriver& driver : drivers_) driver(scene_);
  // The travel bound accumulates over the steps since the last build (the largest step of any
  // wall each step, a conservative bound of every wall's own sum).
  double stepTravel = 0.0;
  for (std::size_t w = 0; w < scene_.walls.size(); ++w) {
    Wall& wall = scene_.walls[w];
    const double reach = w < wallReach_.size() ? wallReach_[w] : 0.0;
    stepTravel = std::max(stepTravel,
                          (wall.velocity.norm() + wall.angularVelocity.norm() * reach) * scene_.dt);
    wall.advance(scene_.dt);
  }
  wallTravel_ += stepTravel;
}

bool Simulation::updateNeighbours() {
  const Particles& particles = scene_.particles;
  // Pairs stay valid while no particle moved more than half the skin; wall candidates while a
  // particle's and the wall surface's motion together stay below the skin.
  if (grid_.hasList(particles.size())) {
    const double moved = scene_.bodies.empty() ? std::sqrt(movedSquared_)
                                               : grid_.maxDisplacement(particles.position);
    if (2.0 * moved <= grid_.skin() && moved + wallTravel_ <= grid_.skin()) return false;
  }

  std::vector<ParticlePair>& pairs = pairScratch_;  // the list before the last, its buffer reused
  const double particleFilm = filmThickness(scene_.particleLaw);
  grid_.build(particles.position, particles.radius, pairs, 2.0 * particleFilm);
  if (!scene_.bodies.empty()) {
    // Members of one clump never touch each other: the body is rigid.
    std::erase_if(pairs, [&](const ParticlePair& pair) {
      return particles.body[pair.i] >= 0 && particles.body[pair.i] == particles.body[pair.j];
    });
  }
  pairs_.adopt(std::move(pairs), particles.size());
  wallContacts_.adopt(
      findWallCandidates(particles, scene_.walls, grid_.skin() + filmThickness(scene_.wallLaw)),
      particles.size());
  wallTravel_ = 0.0;
  movedSquared_ = 0.0;
  wallReach_.assign(scene_.walls.size(), 0.0);
  for (std::size_t w = 0; w < scene_.walls.size(); ++w) {
    for (std::size_t p = 0; p < particles.size(); ++p) {
      wallReach_[w] =
          std::max(wallReach_[w], (particles.position[p] - scene_.walls[w].pose.position).norm() +
                                      particles.radius[p]);
    }
  }
  return true;
}

void Simulation::computeContactForces() {
  computePairForces(scene_.particles, scene_.particleLaw, scene_.inertialMassScale, scene_.dt,
                    pairs_, pairSums_);
  computeWallForces(scene_.particles, scene_.walls, scene_.wallLaw, scene_.inertialMassScale,
                    scene_.dt, wallContacts_);
}

void Simulation::applyContactForces() {
  gatherContactForces(pairs_, wallContacts_, scene_.particles, pairSums_);
  accumulateWallLoads(wallContacts_, scene_.walls);
}

void Simulation::integrate() {
  const LeapfrogSettings settings{scene_.gravity, scene_.localDamping, scene_.inertialMassScale};
  movedSquared_ = integrateLeapfrog(scene_.particles, settings, scene_.dt, &grid_.reference());
  integrateBodies();
}

void Simulation::integrateBodies() {
  if (scene_.bodies.empty()) return;
  const LeapfrogSettings settings{scene_.gravity, scene_.localDamping, scene_.inertialMassScale};
  integrateClumps(scene_.bodies, scene_.particles, settings, scene_.dt);
}

void Simulation::persist(StateArchive& archive) {
  persistScene(archive, scene_);
  archive.tag("neighbours");
  grid_.persist(archive);
  pairs_.persist(archive);
  wallContacts_.persist(archive);
  archive.value(movedSquared_);
  archive.value(wallTravel_);
  archive.array(wallReach_);
}

double Simulation::kineticEnergy() const {
  return hmadem::kineticEnergy(scene_.particles, scene_.inertialMassScale) +
         clumpKineticEnergy(scene_.bodies, scene_.inertialMassScale);
}

void Simulation::checkFinite() const {
  const Particles& particles = scene_.particles;
  for (std::size_t p = 0; p < particles.size(); ++p) {
    if (!particles.position[p].allFinite() || !particles.velocity[p].allFinite()) {
      throw InstabilityError(fmt::format(
          "particle {} has a non-finite position or velocity at t = {:.6g} s (step {}): the time "
          "step is too large for the contact stiffness, or a wall moved too fast",
          p, scene_.time, scene_.step));
    }
  }
}

}  // namespace hmadem
