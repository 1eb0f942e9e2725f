#pragma once
// The Scene: everything a step reads and writes — particles, walls, contact laws, clock.
// No global state: a program may hold several scenes.

#include <cstdint>
#include <vector>

#include "hmadem/contact/contact_model.hpp"
#include "hmadem/core/particles.hpp"
#include "hmadem/core/rigid_bodies.hpp"
#include "hmadem/geometry/wall.hpp"

namespace hmadem {

struct Scene {
  Particles particles;
  RigidBodies bodies;  // clumps: owners of the particles whose body ≥ 0
  std::vector<Wall> walls;
  ContactModel particleLaw;  // particle–particle contacts
  ContactModel wallLaw;      // particle–wall contacts (a wall acts as a mirror particle)

  Vec3 gravity{0.0, 0.0, -9.81};   // m/s², acts on the true mass
  double localDamping = 0.3;       // Cundall non-viscous damping α (PFC and YADE default style)
  double inertialMassScale = 1.0;  // density scaling: inertial mass = scale × true mass
  double dt = 0.0;                 // s
  double time = 0.0;               // s
  std::uint64_t step = 0;
};

}  // namespace hmadem
