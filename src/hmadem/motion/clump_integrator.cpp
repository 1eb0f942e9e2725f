#include "hmadem/motion/clump_integrator.hpp"

#include <array>
#include <cmath>

#include "hmadem/core/parallel.hpp"
#include "hmadem/motion/local_damping.hpp"

namespace hmadem {
namespace {

// ω = R I⁻¹ Rᵀ L.
Vec3 angularVelocityOf(const Quat& q, const Vec3& angularMomentum, const Vec3& inertia) {
  const Vec3 bodyL = q.conjugate() * angularMomentum;
  return q * bodyL.cwiseQuotient(inertia);
}

}  // namespace

Quat freeRotation(const Quat& orientation, const Vec3& angularMomentum, const Vec3& inertia,
                  double dt) {
  // Under H_k = L_k²/(2 I_k) alone the body turns about its axis k at the rate L_k/I_k while L
  // stays fixed in the world, so its body-frame components turn the opposite way.
  static constexpr std::array<int, 5> kAxis{0, 1, 2, 1, 0};
  static constexpr std::array<double, 5> kFraction{0.5, 0.5, 1.0, 0.5, 0.5};
  Quat q = orientation;
  Vec3 bodyL = q.conjugate() * angularMomentum;
  for (std::size_t s = 0; s < kAxis.size(); ++s) {
    const int k = kAxis[s];
    const double angle = bodyL[k] / inertia[k] * kFraction[s] * dt;
    const Quat turn(Eigen::AngleAxisd(angle, Vec3::Unit(k)));
    q = q * turn;
    bodyL = turn.conjugate() * bodyL;
  }
  return q.normalized();
}

void placeClumpMembers(const RigidBodies& bodies, Particles& particles) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(bodies.size());
#pragma omp parallel for schedule(static) if (n > kParallelThreshold)
  for (std::ptrdiff_t b = 0; b < n; ++b) {
    const Mat3 r = bodies.orientation[b].toRotationMatrix();
    for (std::uint32_t m = bodies.memberBegin(b); m < bodies.memberEnd(b); ++m) {
      const std::uint32_t p = bodies.member[m];
      const Vec3 arm = r * bodies.memberOffset[m];
      particles.position[p] = bodies.position[b] + arm;
      particles.velocity[p] = bodies.velocity[b] + bodies.angularVelocity[b].cross(arm);
      particles.angularVelocity[p] = bodies.angularVelocity[b];
    }
  }
}

void integrateClumps(RigidBodies& bodies, Particles& particles, const LeapfrogSettings& settings,
                     double dt) {
  const std::ptrdiff_t n = static_cast<std::ptrdiff_t>(bodies.size());
  const double alpha = settings.localDamping;
  const double scale = settings.inertialMassScale;
#pragma omp parallel for schedule(static) if (n > kParallelThreshold)
  for (std::ptrdiff_t b = 0; b < n; ++b) {
    const Vec3 centre = bodies.position[b];
    Vec3 force = bodies.mass[b] * settings.gravity;
    Vec3 torque = Vec3::Zero();
    for (std::uint32_t m = bodies.memberBegin(b); m < bodies.memberEnd(b); ++m) {
      const std::uint32_t p = bodies.member[m];
      const Vec3 f = particles.force[p] + particles.externalForce[p];
      force += f;
      torque += (particles.position[p] - centre).cross(f) + particles.torque[p];
    }
    if (alpha > 0.0) {
      force = dampedLocally(force, bodies.velocity[b], alpha);
      torque = dampedLocally(torque, bodies.angularVelocity[b], alpha);
    }
    bodies.velocity[b] += (dt / (scale * bodies.mass[b])) * force;
    bodies.position[b] += dt * bodies.velocity[b];

    const Vec3 inertia = scale * bodies.principalInertia[b];
    bodies.angularMomentum[b] += dt * torque;
    bodies.orientation[b] =
        freeRotation(bodies.orientation[b], bodies.angularMomentum[b], inertia, dt);
    bodies.angularVelocity[b] =
        angularVelocityOf(bodies.orientation[b], bodies.angularMomentum[b], inertia);
  }
  placeClumpMembers(bodies, particles);
}

double clumpKineticEnergy(const RigidBodies& bodies, double inertialMassScale) {
  double sum = 0.0;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    sum += inertialMassScale * bodies.mass[b] * bodies.velocity[b].squaredNorm() +
           bodies.angularMomentum[b].dot(bodies.angularVelocity[b]);
  }
  return 0.5 * sum;
}

}  // namespace hmadem
