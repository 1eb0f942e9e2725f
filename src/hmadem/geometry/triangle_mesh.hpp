#pragma once
// Triangle mesh of a wall (funnels, imported STL molds, the faceted mold of chapter 7 of the
// founding document). Built once, then read only: vertices (welded), triangles as vertex indices,
// unit normals by the right-hand rule, the adjacency that the narrow phase needs to tell one
// contact region from several (triangles around each vertex, neighbour across each edge), and a
// uniform grid over the triangles.

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "hmadem/core/types.hpp"
#include "hmadem/geometry/triangle_grid.hpp"

namespace hmadem {

class TriangleMesh {
 public:
  TriangleMesh() = default;
  // Throws InputError for an index out of range or a mesh with no triangle of non-zero area.
  // Triangles of zero area (slivers common in CAD exports) are dropped and counted.
  TriangleMesh(std::vector<Vec3> vertices, std::vector<TriangleIndices> triangles);
  // From independent facets, as STL stores them: equal corner positions become one vertex.
  static TriangleMesh fromFacets(const std::vector<std::array<Vec3, 3>>& facets);

  const std::vector<Vec3>& vertices() const { return vertices_; }
  const std::vector<TriangleIndices>& triangles() const { return triangles_; }
  const std::vector<Vec3>& normals() const { return normals_; }
  std::size_t size() const { return triangles_.size(); }
  std::size_t droppedDegenerate() const { return droppedDegenerate_; }
  const TriangleGrid& grid() const { return grid_; }
  const Vec3& boxMin() const { return boxMin_; }
  const Vec3& boxMax() const { return boxMax_; }

  // Triangles that use vertex v, in increasing index order.
  std::span<const std::uint32_t> trianglesAtVertex(std::uint32_t v) const {
    return {vertexTriangles_.data() + vertexStart_[v], vertexStart_[v + 1] - vertexStart_[v]};
  }
  // The triangle across edge e of triangle t (e = 0: AB, 1: BC, 2: CA), or −1 where the edge is
  // a boundary or is shared by more than two triangles.
  std::int32_t edgeNeighbour(std::uint32_t t, int e) const { return edgeNeighbours_[t][e]; }

 private:
  std::vector<Vec3> vertices_;
  std::vector<TriangleIndices> triangles_;
  std::vector<Vec3> normals_;
  std::vector<std::uint32_t> vertexStart_;      // size vertices + 1
  std::vector<std::uint32_t> vertexTriangles_;  // triangles around each vertex, row by row
  std::vector<std::array<std::int32_t, 3>> edgeNeighbours_;
  TriangleGrid grid_;
  Vec3 boxMin_ = Vec3::Zero();
  Vec3 boxMax_ = Vec3::Zero();
  std::size_t droppedDegenerate_ = 0;
};

}  // namespace hmadem
