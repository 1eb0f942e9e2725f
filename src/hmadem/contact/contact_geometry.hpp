#pragma once
// The shared interface of all contact laws (STYLE.md habit 2): a law is a small value type with
//   ContactForce force(const ContactGeometry&, ContactHistory&, double dt) const;
// used the same way for particle–particle and particle–wall contacts.

#include <cstdint>

#include "hmadem/core/types.hpp"

namespace hmadem {

// Kinematics of one contact at the current step, built by the narrow phase.
struct ContactGeometry {
  Vec3 normal;            // unit, from particle j (or the wall) toward particle i
  double overlap = 0.0;   // δ = R_a + R_b − distance of the spheres (m); > 0 when they overlap
  Vec3 relativeVelocity;  // velocity of i minus that of j (or of the wall) at the contact point
                          // (m/s)
  double sumRadii = 0.0;  // R_a + R_b; a wall acts as a mirror particle: 2 R_a (DESIGN.md)
  double effectiveRadius = 0.0;  // R_a R_b / (R_a + R_b); for a wall R_a
  double effectiveMass = 0.0;    // m_a m_b / (m_a + m_b); for a wall m_a (kg)
  // Mastic film between the two stone surfaces when both are coated (CoatedStoneLaw): 2t for two
  // particles, t against a bare wall. The contact exists while overlap + film > 0. 0 for the
  // laws without a film, whose contacts exist while overlap > 0.
  double film = 0.0;
};

// Per-contact state carried from step to step. 104 bytes; kept in arrays parallel to the contact
// list and carried over when the neighbour list is rebuilt.
struct ContactHistory {
  Vec3 shearForce = Vec3::Zero();   // tangential force carried with the contact frame (N)
  Vec3 shearKelvin = Vec3::Zero();  // Kelvin-element displacement in shear (Burgers, m)
  Vec3 coreShear = Vec3::Zero();    // tangential force of the stone-on-stone contact (N)
  double normalForce = 0.0;         // normal force of the previous step (N)
  double normalKelvin = 0.0;        // Kelvin-element displacement, normal (Burgers, m)
  double overlap = 0.0;             // overlap of the previous step (m)
  std::uint32_t active = 0;         // 0: the contact is new at this step (eq. 2.38–2.40)
  std::uint32_t flags = 0;          // law-specific bits (e.g. sliding)
};

// Force on particle i: normal·n + tangential (tangential ⟂ n). Particle j (or the wall) gets the
// opposite. `normal` ≥ 0 for laws without tension.
struct ContactForce {
  double normal = 0.0;
  Vec3 tangential = Vec3::Zero();
};

// Keeps a carried shear vector in the tangent plane of the current normal, with its magnitude,
// so that it rotates with the contact frame (as LIGGGHTS and PFC do).
inline void rotateIntoTangentPlane(Vec3& shear, const Vec3& normal) {
  const double before = shear.squaredNorm();
  if (before == 0.0) return;
  shear -= shear.dot(normal) * normal;
  const double after = shear.squaredNorm();
  if (after > 0.0) shear *= std::sqrt(before / after);
}

}  // namespace hmadem
