#pragma once
// Leapfrog integration (eq. 2.6–2.10 of the founding document) with Cundall's local non-viscous
// damping, applied per component as PFC and YADE do: F_d = F − α |F| sign(v).

#include <vector>

#include "hmadem/core/particles.hpp"
#include "hmadem/motion/local_damping.hpp"

namespace hmadem {

struct LeapfrogSettings {
  Vec3 gravity{0.0, 0.0, -9.81};   // acts on the true mass
  double localDamping = 0.3;       // α
  double inertialMassScale = 1.0;  // density scaling of translational and rotational inertia
};

// Advances velocities from t − dt/2 to t + dt/2 and positions from t to t + dt. Particles with
// kFixed keep their velocity and move with it. Clump members (body ≥ 0) are left to the body
// stage (motion/clump_integrator.hpp).
// With `reference` (positions of the last neighbour build, one per particle) it also returns the
// largest squared displacement from them of the particles it moved, in the same pass (0 without).
double integrateLeapfrog(Particles& particles, const LeapfrogSettings& settings, double dt,
                         const std::vector<Vec3>* reference = nullptr);

// integrateLeapfrog's step of one particle p (free, fixed or a clump member, as above); returns
// its squared displacement from (*reference)[p], or 0 without a reference (`track` false).
inline double advanceParticle(Particles& particles, const LeapfrogSettings& settings, double dt,
                              const std::vector<Vec3>* reference, bool track, std::size_t p) {
  if (particles.body[p] >= 0) return 0.0;  // a clump member moves with its body
  const auto moved = [&] {
    return track ? (particles.position[p] - (*reference)[p]).squaredNorm() : 0.0;
  };
  if (particles.isFixed(p)) {
    particles.position[p] += dt * particles.velocity[p];
    return moved();
  }
  const double alpha = settings.localDamping;
  const double scale = settings.inertialMassScale;
  const double mass = particles.mass[p];
  const double factor = particles.inertiaFactor[p];  // 1 without size-dependent scaling
  const Vec3 total = particles.force[p] + particles.externalForce[p] + mass * settings.gravity;
  const Vec3 force = alpha > 0.0 ? dampedLocally(total, particles.velocity[p], alpha) : total;
  particles.velocity[p] += (dt / (scale * (mass * factor))) * force;
  particles.position[p] += dt * particles.velocity[p];
  if (particles.rotates(p)) {
    const Vec3 torque =
        alpha > 0.0 ? dampedLocally(particles.torque[p], particles.angularVelocity[p], alpha)
                    : particles.torque[p];
    particles.angularVelocity[p] += (dt / (scale * (particles.inertia[p] * factor))) * torque;
  }
  return moved();
}

// Whether integrateLeapfrog tracks the displacements against `reference`.
inline bool tracksDisplacement(const Particles& particles, const std::vector<Vec3>* reference) {
  return reference != nullptr && reference->size() == particles.size();
}

// ½ Σ m_inertial v² + ½ Σ I_inertial ω² at the half step (J), free spheres only.
double kineticEnergy(const Particles& particles, double inertialMassScale);

}  // namespace hmadem
