#pragma once
// The force kernels of the DEM cycle. OpenMP lives here and in motion/leapfrog.cpp only
// (STYLE.md habit 5). Every kernel writes only what its own loop index owns.

#include <vector>

#include "hmadem/contact/contact_model.hpp"
#include "hmadem/contact/pair_contacts.hpp"
#include "hmadem/contact/wall_contacts.hpp"
#include "hmadem/core/particles.hpp"
#include "hmadem/geometry/wall.hpp"

namespace hmadem {

// Narrow phase and contact law of every Verlet pair.
void computePairForces(const Particles& particles, const ContactModel& law, double massScale,
                       double dt, PairContacts& contacts);

// Narrow phase and contact law of every particle–wall candidate.
void computeWallForces(const Particles& particles, const std::vector<Wall>& walls,
                       const ContactModel& law, double massScale, double dt,
                       WallContacts& contacts);

// Each particle sums its pair and wall forces in a fixed order into force and torque.
void gatherContactForces(const PairContacts& pairs, const WallContacts& walls,
                         Particles& particles);

// Each wall receives the reaction of its contacts (serial, in candidate order: deterministic).
void accumulateWallLoads(const WallContacts& contacts, std::vector<Wall>& walls);

}  // namespace hmadem
