#pragma once
// The force kernels of the DEM cycle (OpenMP lives in a few named kernels, STYLE.md habit 5: these,
// motion/leapfrog, the neighbour builds and engine/parallel_step). Every kernel writes only what
// its own loop index owns.

#include <vector>

#include "hmadem/contact/contact_model.hpp"
#include "hmadem/contact/pair_contacts.hpp"
#include "hmadem/contact/wall_contacts.hpp"
#include "hmadem/core/particles.hpp"
#include "hmadem/geometry/wall.hpp"

namespace hmadem {

// How the pair forces reach the particles' force and torque. kGather: through
// gatherContactForces, each particle summing its pairs in pair order (any thread count).
// kDirect: the pair kernel runs on one thread and adds each pair's force and torques to its two
// particles as it goes, in the same pair order, so the sums are the same bits without the
// gather's second pass over the results; gatherContactForces then adds the walls only.
enum class PairSums { kGather, kDirect };
// kDirect where the pair kernel would run on one thread anyway (one OpenMP thread, or too few
// pairs to share), kGather otherwise.
PairSums pairSumsFor(std::size_t pairCount);

// Narrow phase and contact law of every Verlet pair. Every pair's result is written in both
// modes (contact verification reads it).
void computePairForces(Particles& particles, const ContactModel& law, double massScale, double dt,
                       PairContacts& contacts, PairSums sums);

// Narrow phase and contact law of every particle–wall candidate.
void computeWallForces(const Particles& particles, const std::vector<Wall>& walls,
                       const ContactModel& law, double massScale, double dt,
                       WallContacts& contacts);

// The same two kernels as work-shared loops of the caller's parallel region (kGather), each
// thread its static share, without a barrier at the end (engine/parallel_step.cpp).
void sharePairForces(Particles& particles, const ContactModel& law, double massScale, double dt,
                     PairContacts& contacts);
void shareWallForces(const Particles& particles, const std::vector<Wall>& walls,
                     const ContactModel& law, double massScale, double dt, WallContacts& contacts);

// Each particle sums its pair and wall forces in a fixed order into force and torque (kDirect:
// its wall forces onto the pair sums already there).
void gatherContactForces(const PairContacts& pairs, const WallContacts& walls, Particles& particles,
                         PairSums sums);

// One particle's kGather sum: its pairs in pair order, then its walls.
inline void gatherParticleForces(const PairContacts& pairs, const WallContacts& walls,
                                 Particles& particles, std::size_t p) {
  const auto& results = pairs.results();
  Vec3 force = Vec3::Zero();
  Vec3 torque = Vec3::Zero();
  for (std::uint32_t e = pairs.entryBegin(p); e < pairs.entryEnd(p); ++e) {
    const std::uint32_t code = pairs.entry(e);
    const PairContactResult& r = results[code >> 1];
    if ((code & 1u) == 0) {
      force += r.force;
      torque += r.armI * r.moment;
    } else {
      force -= r.force;
      torque += r.armJ * r.moment;
    }
  }
  for (std::uint32_t c = walls.candidateBegin(p); c < walls.candidateEnd(p); ++c) {
    for (const WallSlot& slot : walls.slots(c)) {
      force += slot.force;
      torque += slot.torque;
    }
  }
  particles.force[p] = force;
  particles.torque[p] = torque;
}

// Each wall receives the reaction of its contacts (serial, in candidate order: deterministic).
void accumulateWallLoads(const WallContacts& contacts, std::vector<Wall>& walls);

}  // namespace hmadem
