#include "hmadem/core/rigid_bodies.hpp"

namespace hmadem {

std::size_t RigidBodies::addBody(const Vec3& centreOfMass, const Quat& q, double mass_kg,
                                 double volume_m3, const Vec3& principalInertia_kg_m2,
                                 const std::vector<std::uint32_t>& members,
                                 const std::vector<Vec3>& offsets) {
  position.push_back(centreOfMass);
  orientation.push_back(q.normalized());
  velocity.push_back(Vec3::Zero());
  angularMomentum.push_back(Vec3::Zero());
  angularVelocity.push_back(Vec3::Zero());
  mass.push_back(mass_kg);
  volume.push_back(volume_m3);
  principalInertia.push_back(principalInertia_kg_m2);
  member.insert(member.end(), members.begin(), members.end());
  memberOffset.insert(memberOffset.end(), offsets.begin(), offsets.end());
  memberStart.push_back(static_cast<std::uint32_t>(member.size()));
  return position.size() - 1;
}

Mat3 RigidBodies::worldInertia(std::size_t b) const {
  const Mat3 r = orientation[b].toRotationMatrix();
  return r * principalInertia[b].asDiagonal() * r.transpose();
}

void RigidBodies::setAngularVelocity(std::size_t b, const Vec3& omega, double inertialMassScale) {
  angularVelocity[b] = omega;
  angularMomentum[b] = inertialMassScale * (worldInertia(b) * omega);
}

}  // namespace hmadem
