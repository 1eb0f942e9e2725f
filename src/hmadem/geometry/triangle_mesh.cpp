#include "hmadem/geometry/triangle_mesh.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <tuple>

#include "hmadem/core/error.hpp"

namespace hmadem {

TriangleMesh::TriangleMesh(std::vector<Vec3> vertices, std::vector<TriangleIndices> triangles)
    : vertices_(std::move(vertices)) {
  const std::size_t nv = vertices_.size();
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (std::uint32_t v : triangles[t]) {
      if (v >= nv) {
        throw InputError(
            {"", "triangles", std::nullopt, "vertex indices < " + std::to_string(nv)},
            "triangle " + std::to_string(t) + " refers to vertex " + std::to_string(v));
      }
    }
  }
  for (const Vec3& v : vertices_) {
    if (!v.allFinite()) {
      throw InputError({"", "vertices", std::nullopt, "finite coordinates"},
                       "mesh vertex is not finite");
    }
  }
  // Zero area: relative to the squared longest edge, so that the test does not depend on units.
  for (const TriangleIndices& tri : triangles) {
    const Vec3 &a = vertices_[tri[0]], &b = vertices_[tri[1]], &c = vertices_[tri[2]];
    const Vec3 n = (b - a).cross(c - a);
    const double edge2 =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (!(n.squaredNorm() > 1e-24 * edge2 * edge2)) {
      ++droppedDegenerate_;
      continue;
    }
    triangles_.push_back(tri);
    normals_.push_back(n.normalized());
  }
  if (triangles_.empty()) {
    throw InputError({"", "triangles", std::nullopt, "at least one triangle of non-zero area"},
                     "mesh has no usable triangle");
  }

  boxMin_ = vertices_[triangles_[0][0]];
  boxMax_ = boxMin_;
  vertexStart_.assign(nv + 1, 0);
  for (const TriangleIndices& tri : triangles_) {
    for (std::uint32_t v : tri) {
      ++vertexStart_[v + 1];
      boxMin_ = boxMin_.cwiseMin(vertices_[v]);
      boxMax_ = boxMax_.cwiseMax(vertices_[v]);
    }
  }
  for (std::size_t v = 0; v < nv; ++v) vertexStart_[v + 1] += vertexStart_[v];
  vertexTriangles_.resize(vertexStart_.back());
  std::vector<std::uint32_t> fill(vertexStart_.begin(), vertexStart_.end() - 1);
  for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
    for (std::uint32_t v : triangles_[t]) vertexTriangles_[fill[v]++] = t;
  }

  // Edge neighbours: sort (low vertex, high vertex, triangle, edge) and pair equal edges.
  std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t, int>> edges;
  edges.reserve(3 * triangles_.size());
  for (std::uint32_t t = 0; t < triangles_.size(); ++t) {
    for (int e = 0; e < 3; ++e) {
      const std::uint32_t p = triangles_[t][e], q = triangles_[t][(e + 1) % 3];
      edges.emplace_back(std::min(p, q), std::max(p, q), t, e);
    }
  }
  std::sort(edges.begin(), edges.end());
  edgeNeighbours_.assign(triangles_.size(), {-1, -1, -1});
  for (std::size_t i = 0; i < edges.size();) {
    std::size_t j = i;
    while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
           std::get<1>(edges[j]) == std::get<1>(edges[i])) {
      ++j;
    }
    if (j - i == 2) {  // manifold edge; boundary (1) and non-manifold (> 2) edges keep −1
      const std::uint32_t t0 = std::get<2>(edges[i]), t1 = std::get<2>(edges[i + 1]);
      edgeNeighbours_[t0][std::get<3>(edges[i])] = static_cast<std::int32_t>(t1);
      edgeNeighbours_[t1][std::get<3>(edges[i + 1])] = static_cast<std::int32_t>(t0);
    }
    i = j;
  }

  grid_ = TriangleGrid(vertices_, triangles_);
}

TriangleMesh TriangleMesh::fromFacets(const std::vector<std::array<Vec3, 3>>& facets) {
  // Exact welding: STL repeats each corner with the same digits, so equal positions are equal
  // doubles; a tolerance would also merge distinct nearby vertices of a fine mesh.
  std::map<std::array<double, 3>, std::uint32_t> index;
  std::vector<Vec3> vertices;
  std::vector<TriangleIndices> triangles;
  triangles.reserve(facets.size());
  for (const auto& facet : facets) {
    TriangleIndices tri{};
    for (int k = 0; k < 3; ++k) {
      const std::array<double, 3> key{facet[k].x(), facet[k].y(), facet[k].z()};
      auto [it, inserted] = index.try_emplace(key, static_cast<std::uint32_t>(vertices.size()));
      if (inserted) vertices.push_back(facet[k]);
      tri[k] = it->second;
    }
    triangles.push_back(tri);
  }
  return TriangleMesh(std::move(vertices), std::move(triangles));
}

}  // namespace hmadem
