#include "hmadem/geometry/triangle_grid.hpp"

#include <limits>
#include <numeric>

namespace hmadem {

TriangleGrid::TriangleGrid(const std::vector<Vec3>& vertices,
                           const std::vector<TriangleIndices>& triangles) {
  if (triangles.empty()) return;
  boxMin_ = Vec3::Constant(std::numeric_limits<double>::infinity());
  boxMax_ = -boxMin_;
  double meanSize = 0.0;
  std::vector<Vec3> triMin(triangles.size()), triMax(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    const Vec3& a = vertices[triangles[t][0]];
    const Vec3& b = vertices[triangles[t][1]];
    const Vec3& c = vertices[triangles[t][2]];
    triMin[t] = a.cwiseMin(b).cwiseMin(c);
    triMax[t] = a.cwiseMax(b).cwiseMax(c);
    boxMin_ = boxMin_.cwiseMin(triMin[t]);
    boxMax_ = boxMax_.cwiseMax(triMax[t]);
    meanSize += (triMax[t] - triMin[t]).maxCoeff();
  }
  meanSize /= static_cast<double>(triangles.size());
  const Vec3 extent = boxMax_ - boxMin_;
  cellSize_ = meanSize > 0.0 ? meanSize : std::max(extent.maxCoeff(), 1.0);
  // Flat or long meshes would get too many cells at the mean size: bound the cell count.
  const double maxCells = std::max(64.0, 8.0 * static_cast<double>(triangles.size()));
  for (;;) {
    double cells = 1.0;
    for (int a = 0; a < 3; ++a) cells *= std::max(1.0, std::ceil(extent[a] / cellSize_));
    if (cells <= maxCells) break;
    cellSize_ *= 1.25;
  }
  for (int a = 0; a < 3; ++a) {
    dims_[a] = static_cast<int>(std::max(1.0, std::ceil(extent[a] / cellSize_)));
  }

  const std::size_t cellCount = static_cast<std::size_t>(dims_[0]) * dims_[1] * dims_[2];
  std::vector<std::uint32_t> counts(cellCount + 1, 0);
  triangleCells_.resize(triangles.size());
  std::vector<std::array<std::int32_t, 3>> triHigh(triangles.size());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    for (int a = 0; a < 3; ++a) {
      triangleCells_[t][a] = cellOf(triMin[t][a], a);
      triHigh[t][a] = cellOf(triMax[t][a], a);
    }
  }
  auto forEachCell = [&](std::size_t t, auto&& f) {
    const auto& l = triangleCells_[t];
    const auto& h = triHigh[t];
    for (int k = l[2]; k <= h[2]; ++k)
      for (int j = l[1]; j <= h[1]; ++j)
        for (int i = l[0]; i <= h[0]; ++i) f(index(i, j, k));
  };
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    forEachCell(t, [&](std::size_t cell) { ++counts[cell + 1]; });
  }
  std::partial_sum(counts.begin(), counts.end(), counts.begin());
  cellStart_ = counts;
  cellTriangles_.resize(cellStart_.back());
  for (std::size_t t = 0; t < triangles.size(); ++t) {
    forEachCell(t, [&](std::size_t cell) {
      cellTriangles_[counts[cell]++] = static_cast<std::uint32_t>(t);
    });
  }
}

}  // namespace hmadem
