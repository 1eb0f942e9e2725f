#pragma once
// VTK XML PolyData (.vtp) files that ParaView and VTK open: particles as points with one vertex
// cell each (so they render without a filter; use a Glyph filter scaled by `radius` for
// spheres), and wall meshes as triangles. Plain data in, no engine types but Vec3. Positions
// and velocities are SI (m, m/s); docs/formats/outputs.md says so to users.
//
// Encoding: raw binary in an appended block (header_type UInt64, native byte order declared in
// the file): the fastest to write, the smallest file, exact doubles, and read by VTK >= 6.

#include <array>
#include <cstdint>
#include <span>
#include <string>

#include "hmadem/core/types.hpp"

namespace hmadem::io {

// The particles to write. Every non-empty span has one entry per particle; an empty one is
// left out of the file.
struct ParticleView {
  std::span<const Vec3> position;      // m
  std::span<const Vec3> velocity;      // m/s
  std::span<const double> radius;      // m
  std::span<const std::int32_t> body;  // clump or body id, -1 for none
};

// An extra per-point (or per-cell for meshes) scalar array, e.g. "contacts" or "stress_Pa".
struct ScalarArray {
  std::string name;
  std::span<const double> values;
};

// A triangle mesh: vertex positions (m) and three vertex indices per triangle (the layout of
// the engine's TriangleMesh, so its vertices() and triangles() pass straight in).
struct TriangleMeshView {
  std::span<const Vec3> vertices;
  std::span<const std::array<std::uint32_t, 3>> triangles;
};

// Writes particles with point data `radius`, `velocity` (3 components), `body` and any
// `extra` arrays. Throws std::invalid_argument on mismatched sizes, std::runtime_error when the
// file cannot be written.
void writeParticlesVtp(const std::string& path, const ParticleView& particles,
                       std::span<const ScalarArray> extra = {});

// Writes a wall mesh (points + polys); `cellData` arrays have one value per triangle.
void writeTrianglesVtp(const std::string& path, const TriangleMeshView& mesh,
                       std::span<const ScalarArray> cellData = {});

}  // namespace hmadem::io
