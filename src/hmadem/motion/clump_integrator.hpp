#pragma once
// The body stage of the DEM cycle for clumps: member contact forces summed onto their body, the
// rigid-body equations (eq. 2.4 of the founding document: m dv/dt = ΣF, dL/dt = ΣM with the full
// inertia tensor) advanced by leapfrog, and the members placed back on the body.
//
// Translation: leapfrog as for spheres (eq. 2.6–2.10), gravity on the true mass, Cundall local
// damping per component. Rotation: the angular momentum L (world) is kicked by the torque at the
// half step, and the orientation is advanced over dt by the symmetric splitting of the free rigid
// rotor into exact rotations about the principal axes (Dullweber, Leimkuhler & McLachlan 1997,
// J. Chem. Phys. 107, 5840): x(dt/2) y(dt/2) z(dt) y(dt/2) x(dt/2). Each sub-step is an exact
// rotation (no small-angle expansion), the scheme is symplectic and time-reversible, L is
// conserved to round-off without torque and the energy error stays bounded (no drift).

#include "hmadem/core/particles.hpp"
#include "hmadem/core/rigid_bodies.hpp"
#include "hmadem/motion/leapfrog.hpp"

namespace hmadem {

// Sums each body's member forces, external forces and torques in member order (deterministic, no
// atomics), integrates the bodies, then sets member positions, velocities v + ω × r and angular
// velocities ω.
void integrateClumps(RigidBodies& bodies, Particles& particles, const LeapfrogSettings& settings,
                     double dt);

// Places the members of every body at its pose and gives them the body's rigid velocity.
void placeClumpMembers(const RigidBodies& bodies, Particles& particles);

// Orientation after a free rotation over dt with world angular momentum L (constant over the
// step) and principal inertia I: the splitting above.
Quat freeRotation(const Quat& orientation, const Vec3& angularMomentum, const Vec3& inertia,
                  double dt);

// ½ m_inertial v² + ½ L·ω of every body (J).
double clumpKineticEnergy(const RigidBodies& bodies, double inertialMassScale);

}  // namespace hmadem
