#pragma once
// Triangle-mesh wall, two-sided. A sphere resting on a tessellated surface touches several
// triangles at once; summing them would multiply the wall force by the number of triangles
// under the sphere. The narrow phase therefore reports one contact per true contact region:
//  1. an edge or vertex contact of a triangle is kept only if it is a local minimum of the
//     distance over the mesh, i.e. no other triangle sharing that edge or vertex is closer (and,
//     where several are equally close, only one of them — a face, else the lowest index — keeps
//     it): this removes the rim contacts of coplanar and convex neighbours;
//  2. contacts whose normals agree within mergeAngle_rad are merged into the deepest: this
//     removes the near-duplicates of a finely tessellated concave surface.
// A concave corner (floor and side) keeps one contact per face. feature = triangle index.

#include <array>
#include <cstdint>
#include <memory>

#include "hmadem/core/types.hpp"
#include "hmadem/geometry/triangle_mesh.hpp"
#include "hmadem/geometry/wall_contact.hpp"

namespace hmadem {

struct MeshWall {
  std::shared_ptr<const TriangleMesh> mesh;
  // Normals closer than this angle belong to one contact region. 10° merges the facets of any
  // tessellation finer than 36 segments per turn but keeps both faces of the 32-plate faceted
  // mold of chapter 7 (11.25° apart), as its separate plates did in the founding document.
  double mergeAngle_rad = 10.0 * kPi / 180.0;

  // Most contact regions one sphere can have with one mesh; beyond that the deepest are kept.
  static constexpr int kMaxContacts = 32;
  using ContactBuffer = std::array<WallContactPoint, kMaxContacts>;

  // Fills `out` with the contacts (local frame) in a fixed order and returns how many. No
  // allocation: candidates come from the mesh grid and are filtered on the fly.
  int collectContacts(const Vec3& localCentre, double radius, ContactBuffer& out) const;

  template <class Emit>
  void contacts(const Vec3& localCentre, double radius, Emit&& emit) const {
    ContactBuffer buffer;
    const int n = collectContacts(localCentre, radius, buffer);
    for (int i = 0; i < n; ++i) emit(buffer[static_cast<std::size_t>(i)]);
  }
};

}  // namespace hmadem
