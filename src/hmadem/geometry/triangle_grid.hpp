#pragma once
// Uniform grid over the triangles of a mesh, for the sphere–mesh broad phase: each triangle is
// listed in every cell its bounding box overlaps (compressed rows, no per-cell vectors). A query
// visits each candidate triangle once, in a fixed order, without allocating: a triangle is
// reported only from the first cell of the query range that it occupies.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "hmadem/core/types.hpp"

namespace hmadem {

using TriangleIndices = std::array<std::uint32_t, 3>;

class TriangleGrid {
 public:
  TriangleGrid() = default;
  // Cell edge: the mean triangle size, enlarged until the grid has at most max(64, 8 N) cells.
  TriangleGrid(const std::vector<Vec3>& vertices, const std::vector<TriangleIndices>& triangles);

  // Calls visit(triangleIndex) once for every triangle whose cells meet the sphere's bounding box.
  template <class Visit>
  void forEachTriangleNear(const Vec3& centre, double radius, Visit&& visit) const {
    if (cellStart_.empty()) return;
    std::array<int, 3> lo{}, hi{};
    for (int a = 0; a < 3; ++a) {
      if (centre[a] + radius < boxMin_[a] || centre[a] - radius > boxMax_[a]) return;
      lo[a] = cellOf(centre[a] - radius, a);
      hi[a] = cellOf(centre[a] + radius, a);
    }
    for (int k = lo[2]; k <= hi[2]; ++k) {
      for (int j = lo[1]; j <= hi[1]; ++j) {
        for (int i = lo[0]; i <= hi[0]; ++i) {
          const std::size_t cell = index(i, j, k);
          for (std::uint32_t e = cellStart_[cell]; e < cellStart_[cell + 1]; ++e) {
            const std::uint32_t t = cellTriangles_[e];
            const auto& r = triangleCells_[t];
            // Report from the first shared cell only, so a triangle spanning cells comes once.
            if (std::max<int>(r[0], lo[0]) == i && std::max<int>(r[1], lo[1]) == j &&
                std::max<int>(r[2], lo[2]) == k) {
              visit(t);
            }
          }
        }
      }
    }
  }

  double cellSize() const { return cellSize_; }
  std::array<int, 3> dimensions() const { return dims_; }

 private:
  int cellOf(double x, int axis) const {
    const double s = std::floor((x - boxMin_[axis]) / cellSize_);
    return static_cast<int>(std::clamp(s, 0.0, static_cast<double>(dims_[axis] - 1)));
  }
  std::size_t index(int i, int j, int k) const {
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(dims_[0]) *
               (static_cast<std::size_t>(j) +
                static_cast<std::size_t>(dims_[1]) * static_cast<std::size_t>(k));
  }

  Vec3 boxMin_ = Vec3::Zero();
  Vec3 boxMax_ = Vec3::Zero();
  double cellSize_ = 1.0;
  std::array<int, 3> dims_{1, 1, 1};
  std::vector<std::uint32_t> cellStart_;                    // size cells + 1
  std::vector<std::uint32_t> cellTriangles_;                // triangle indices, row by row
  std::vector<std::array<std::int32_t, 3>> triangleCells_;  // lowest cell of each triangle's box
};

}  // namespace hmadem
