#include "hmadem/contact/contact_kernels.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>
#include <type_traits>

#include "hmadem/core/parallel.hpp"

namespace hmadem {

PairSums pairSumsFor(std::size_t pairCount) {
  const bool oneThread =
      omp_get_max_threads() == 1 || static_cast<std::ptrdiff_t>(pairCount) <= kParallelThreshold;
  return oneThread ? PairSums::kDirect : PairSums::kGather;
}

namespace {

// The pair kernel. Own region (kOwnRegion): its own parallel loop, or one thread with kDirect.
// Shared: a work-shared loop of the caller's parallel region (kGather), no barrier at its end.
enum class Loop { kOwnRegion, kShared };

template <Loop loop>
void pairForces(Particles& particles, const ContactModel& model, double massScale, double dt,
                PairContacts& contacts, PairSums sums) {
  const auto& pairs = contacts.pairs();
  auto& history = contacts.history();
  auto& results = contacts.results();
  auto& touching = contacts.touchingFlags();
  const auto& x = particles.position;
  const auto& v = particles.velocity;
  const auto& w = particles.angularVelocity;
  const auto& r = particles.radius;
  const auto& m = particles.mass;
  const auto& factor = particles.inertiaFactor;  // the inertia's size factor (1 without)
  const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(pairs.size());
  auto& force = particles.force;
  auto& torque = particles.torque;
  if (sums == PairSums::kDirect) {
    std::fill(force.begin(), force.end(), Vec3::Zero());
    std::fill(torque.begin(), torque.end(), Vec3::Zero());
  }
  const auto sweep = [&](const auto& law, auto direct) {
    const auto step = law.step(dt);  // per-sweep coefficients, hoisted out of the loop
    const double film = 2.0 * law.filmThickness();  // both coated particles' films
    // flatten: the law's force() and its helpers inlined into the loop body. Without it g++ 12
    // calls LinearLaw::force out of line from this lambda; with it a step is 8–12 % faster on one
    // thread and 10–19 % on two (bench/RESULTS.md, "One parallel region a step").
    const auto pair = [&](std::ptrdiff_t k) __attribute__((flatten)) {
      const std::uint32_t i = pairs[k].i, j = pairs[k].j;
      const Vec3 d = x[i] - x[j];
      const double sum = r[i] + r[j];
      const double reach = sum + film;
      const double distanceSquared = d.squaredNorm();
      if (distanceSquared >= reach * reach || distanceSquared == 0.0) {
        if (touching[k] != 0) {  // a result is zero from the moment its pair separates
          touching[k] = 0;
          history[k].active = 0;
          results[k] = PairContactResult{};
        }
        return;
      }
      const double distance = std::sqrt(distanceSquared);
      ContactGeometry g;
      g.normal = d / distance;
      g.overlap = sum - distance;
      const double armI = r[i] - 0.5 * g.overlap;
      const double armJ = r[j] - 0.5 * g.overlap;
      g.relativeVelocity = v[i] - armI * w[i].cross(g.normal) - v[j] - armJ * w[j].cross(g.normal);
      g.sumRadii = sum;
      g.effectiveRadius = r[i] * r[j] / sum;
      const double mi = m[i] * factor[i], mj = m[j] * factor[j];
      g.effectiveMass = massScale * mi * mj / (mi + mj);
      g.film = film;
      const ContactForce f = law.force(g, history[k], step);
      const Vec3 pairForce = f.normal * g.normal + f.tangential;
      const Vec3 moment = -g.normal.cross(f.tangential);
      touching[k] = 1;
      if constexpr (decltype(direct)::value) {  // the gather's operations, in its order
        // Summed at once, so the result is not stored: 64 bytes a contact and step less to
        // write. A separated pair's result is still zeroed above, so that a later gather (the
        // thread count may change) finds zero for every pair that does not touch.
        force[i] += pairForce;
        torque[i] += armI * moment;
        force[j] -= pairForce;
        torque[j] += armJ * moment;
      } else {
        PairContactResult& out = results[k];
        out.force = pairForce;
        out.moment = moment;
        out.armI = armI;
        out.armJ = armJ;
      }
    };
    if constexpr (loop == Loop::kShared) {
#pragma omp for schedule(static) nowait
      for (std::ptrdiff_t k = 0; k < count; ++k) pair(k);
    } else {
#pragma omp parallel for schedule(static) if (!direct && count > kParallelThreshold)
      for (std::ptrdiff_t k = 0; k < count; ++k) pair(k);
    }
  };
  std::visit(
      [&](const auto& law) {
        if (sums == PairSums::kDirect) {
          sweep(law, std::true_type{});
        } else {
          sweep(law, std::false_type{});
        }
      },
      model);
}

template <Loop loop>
void wallForces(const Particles& particles, const std::vector<Wall>& walls,
                const ContactModel& model, double massScale, double dt, WallContacts& contacts) {
  const std::ptrdiff_t count = static_cast<std::ptrdiff_t>(contacts.size());
  std::visit(
      [&](const auto& law) {
        const auto step = law.step(dt);
        const double film = law.filmThickness();  // the particle's film against a bare wall
        const auto contact = [&](std::ptrdiff_t c) __attribute__((flatten)) {  // as `pair`
          const WallCandidate candidate = contacts.candidates()[c];
          const std::size_t p = candidate.particle;
          const Wall& wall = walls[candidate.wall];
          auto& slots = contacts.slots(static_cast<std::size_t>(c));
          const Vec3& centre = particles.position[p];
          const double radius = particles.radius[p];
          // The touching features first, then each one's history from the slot that had the same
          // feature at the previous step (a new feature starts fresh).
          std::array<WallContactPoint, kWallSlots> points;
          std::size_t used = 0;
          wall.forEachContact(centre, radius + film, [&](const WallContactPoint& cp) {
            if (used < kWallSlots) points[used++] = cp;  // more than four at once: ignored
          });
          std::array<ContactHistory, kWallSlots> carried;
          for (std::size_t i = 0; i < used; ++i) {
            carried[i] = ContactHistory{};
            for (const WallSlot& old : slots) {
              if (old.used != 0 && old.feature == points[i].feature) carried[i] = old.history;
            }
          }
          for (std::size_t i = 0; i < used; ++i) {
            const WallContactPoint& cp = points[i];
            WallSlot& slot = slots[i];
            slot.history = carried[i];
            ContactGeometry g;
            g.normal = cp.normal;
            g.overlap = cp.overlap - film;  // the stone's own overlap with the wall
            const double arm = radius - 0.5 * g.overlap;
            const Vec3 point = centre - arm * cp.normal;
            g.relativeVelocity = particles.velocity[p] -
                                 arm * particles.angularVelocity[p].cross(cp.normal) -
                                 wall.surfaceVelocity(point);
            g.sumRadii = 2.0 * radius;  // the wall acts as a mirror particle
            g.effectiveRadius = radius;
            g.effectiveMass = massScale * (particles.mass[p] * particles.inertiaFactor[p]);
            g.film = film;
            const ContactForce f = law.force(g, slot.history, step);
            slot.force = f.normal * cp.normal + f.tangential;
            slot.torque = (-arm * cp.normal).cross(f.tangential);
            slot.point = point;
            slot.feature = cp.feature;
            slot.used = 1;
          }
          for (std::size_t s = used; s < kWallSlots; ++s) {
            if (slots[s].used != 0) slots[s] = WallSlot{};
          }
        };
        if constexpr (loop == Loop::kShared) {
#pragma omp for schedule(static) nowait
          for (std::ptrdiff_t c = 0; c < count; ++c) contact(c);
        } else {
#pragma omp parallel for schedule(static) if (count > kParallelThreshold)
          for (std::ptrdiff_t c = 0; c < count; ++c) contact(c);
        }
      },
      model);
}

}  // namespace

void computePairForces(Particles& particles, const ContactModel& model, double massScale, double dt,
                       PairContacts& contacts, PairSums sums) {
  pairForces<Loop::kOwnRegion>(particles, model, massScale, dt, contacts, sums);
}

void sharePairForces(Particles& particles, const ContactModel& model, double massScale, double dt,
                     PairContacts& contacts) {
  pairForces<Loop::kShared>(particles, model, massScale, dt, contacts, PairSums::kGather);
}

void computeWallForces(const Particles& particles, const std::vector<Wall>& walls,
                       const ContactModel& model, double massScale, double dt,
                       WallContacts& contacts) {
  wallForces<Loop::kOwnRegion>(particles, walls, model, massScale, dt, contacts);
}

void shareWallForces(const Particles& particles, const std::vector<Wall>& walls,
                     const ContactModel& model, double massScale, double dt,
                     WallContacts& contacts) {
  wallForces<Loop::kShared>(particles, walls, model, massScale, dt, contacts);
}

void gatherContactForces(const PairContacts& pairs, const WallContacts& walls, Particles& particles,
                         PairSums sums) {
  if (sums == PairSums::kDirect) {  // the pairs are summed: the walls come after, in order
    for (std::size_t c = 0; c < walls.size(); ++c) {
      const std::size_t p = walls.candidates()[c].particle;
      for (const WallSlot& slot : walls.slots(c)) {
        particles.force[p] += slot.force;
        particles.torque[p] += slot.torque;
      }
    }
    return;
  }
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(particles.size());
#pragma omp parallel for schedule(static) if (n > kParallelThreshold)
  for (std::ptrdiff_t p = 0; p < n; ++p) gatherParticleForces(pairs, walls, particles, p);
}

void accumulateWallLoads(const WallContacts& contacts, std::vector<Wall>& walls) {
  for (Wall& wall : walls) {
    wall.force.setZero();
    wall.torque.setZero();
  }
  for (std::size_t c = 0; c < contacts.size(); ++c) {
    Wall& wall = walls[contacts.candidates()[c].wall];
    for (const WallSlot& slot : contacts.slots(c)) {
      if (slot.used == 0) continue;
      wall.force -= slot.force;
      wall.torque += (slot.point - wall.pose.position).cross(-slot.force);
    }
  }
}

}  // namespace hmadem
