#include "hmadem/engine/clump_builder.hpp"

#include <cmath>
#include <stdexcept>

#include "hmadem/motion/clump_integrator.hpp"

namespace hmadem {
namespace {

// Sets particle p as a member of body b: radius, its share of the body mass.
void makeMember(Particles& particles, std::size_t p, double radius, double mass, std::int32_t b) {
  particles.radius[p] = radius;
  particles.mass[p] = mass;
  particles.inertia[p] = 0.4 * mass * radius * radius;
  particles.body[p] = b;
}

// Centre and velocity by value: they may be a replaced sphere's, and adding members reallocates.
std::size_t attachClump(Scene& scene, const ClumpShape& shape, const Vec3 centre, double d,
                        double density, const Quat& orientation, std::size_t firstMember,
                        const Vec3 velocity) {
  if (!(d > 0.0) || !(density > 0.0)) throw std::invalid_argument("addClump: D_e and ρ > 0");
  Particles& particles = scene.particles;
  RigidBodies& bodies = scene.bodies;
  const double volume = kPi / 6.0 * d * d * d;  // V = π D_e³/6 by definition of D_e
  const double mass = density * kPi / 6.0 * d * d * d;
  double sphereVolumes = 0.0;
  for (double r : shape.radius) sphereVolumes += r * r * r;
  const auto b = static_cast<std::int32_t>(bodies.size());
  std::vector<std::uint32_t> members;
  std::vector<Vec3> offsets;
  for (std::size_t m = 0; m < shape.members(); ++m) {
    const std::size_t p = m == 0 && firstMember < particles.size()
                              ? firstMember
                              : particles.addSphere(centre, 1.0, density);
    const double r = d * shape.radius[m];
    makeMember(particles, p, r, mass * std::pow(shape.radius[m], 3) / sphereVolumes, b);
    members.push_back(static_cast<std::uint32_t>(p));
    offsets.push_back(d * shape.offset[m]);
  }
  bodies.addBody(centre, orientation, mass, volume,
                 density * std::pow(d, 5) * shape.principalInertia, members, offsets);
  bodies.velocity.back() = velocity;
  placeClumpMembers(bodies, particles);
  return static_cast<std::size_t>(b);
}

}  // namespace

std::size_t addClump(Scene& scene, const ClumpShape& shape, const Vec3& centre,
                     double equivalentDiameter_m, double density_kg_m3, const Quat& orientation) {
  return attachClump(scene, shape, centre, equivalentDiameter_m, density_kg_m3, orientation,
                     scene.particles.size(), Vec3::Zero());
}

std::size_t replaceSphereByClump(Scene& scene, std::size_t i, const ClumpShape& shape,
                                 const Quat& orientation) {
  Particles& particles = scene.particles;
  if (i >= particles.size() || particles.body[i] >= 0) {
    throw std::invalid_argument("replaceSphereByClump: not a free sphere");
  }
  const double density = particles.mass[i] / particles.volume(i);
  return attachClump(scene, shape, particles.position[i], 2.0 * particles.radius[i], density,
                     orientation, i, particles.velocity[i]);
}

Quat randomOrientation(std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double u1 = unit(rng), u2 = 2.0 * kPi * unit(rng), u3 = 2.0 * kPi * unit(rng);
  const double a = std::sqrt(1.0 - u1), c = std::sqrt(u1);
  return Quat(c * std::cos(u3), a * std::sin(u2), a * std::cos(u2), c * std::sin(u3));
}

std::size_t replaceSpheresByClumps(Scene& scene, const ClumpShape& shape, double share,
                                   std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const std::size_t n = scene.particles.size();  // appended members are not visited
  std::size_t replaced = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (scene.particles.body[i] >= 0) continue;
    const bool pick = unit(rng) < share;
    const Quat q = randomOrientation(rng);
    if (!pick) continue;
    replaceSphereByClump(scene, i, shape, q);
    ++replaced;
  }
  return replaced;
}

}  // namespace hmadem
