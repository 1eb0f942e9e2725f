#pragma once
// Triangles that show analytic walls in ParaView (walls_NNNN.vtp). Display only: contacts use
// the exact analytic surfaces of geometry/, never these facets.

#include <array>
#include <cstdint>
#include <vector>

#include "hmadem/core/types.hpp"
#include "hmadem/io/vtk_writer.hpp"

namespace hmadem::io {

struct WallMesh {
  std::vector<Vec3> vertices;  // m
  std::vector<std::array<std::uint32_t, 3>> triangles;

  TriangleMeshView view() const { return {vertices, triangles}; }
  // Adds `other`'s triangles (several walls in one file).
  void append(const WallMesh& other);
};

// The lateral surface of a cylinder of `radius` from `baseCentre` along `axis` (any length,
// normalised here) for `height`, as `segments` quads split in two. Vertices lie exactly on the
// surface; the facets are chords, inside it by at most radius * (1 - cos(pi / segments)).
WallMesh cylinderMesh(const Vec3& baseCentre, const Vec3& axis, double radius, double height,
                      int segments = 64);

// A rectangle (plate) centred at `centre` with half-edge vectors `halfU` and `halfV`; its normal
// is halfU x halfV.
WallMesh rectangleMesh(const Vec3& centre, const Vec3& halfU, const Vec3& halfV);

}  // namespace hmadem::io
