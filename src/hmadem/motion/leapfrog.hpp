#pragma once
// Leapfrog integration (eq. 2.6–2.10 of the founding document) with Cundall's local non-viscous
// damping, applied per component as PFC and YADE do: F_d = F − α |F| sign(v).

#include "hmadem/core/particles.hpp"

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

// ½ Σ m_inertial v² + ½ Σ I_inertial ω² at the half step (J), free spheres only.
double kineticEnergy(const Particles& particles, double inertialMassScale);

}  // namespace hmadem
