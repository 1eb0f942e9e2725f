#pragma once
// Hierarchical uniform grid of placed spheres, used to reject overlapping trial positions during
// random placement. A single grid sized to the largest diameter is slow for a 10:1 size ratio
// (a 25 mm cell holds hundreds of 2.36 mm spheres), so spheres are binned by radius into levels a
// factor 2 apart, each level with cells as wide as its largest diameter. A query visits, per
// level, only the cells within (r + r_level_max) of the trial centre: a few cells per level.

#include <vector>

#include "hmadem/core/types.hpp"

namespace hmadem::mix {

class SphereGrid {
 public:
  // The grid covers [xMin, xMax] × [yMin, yMax] across and grows upward from zMin as spheres are
  // inserted. `radii` are all the radii that will be inserted (they choose the levels).
  SphereGrid(double xMin, double xMax, double yMin, double yMax, double zMin,
             const std::vector<double>& radii);

  // True when a sphere at `centre` with `radius` would overlap an inserted sphere.
  bool overlapsAny(const Vec3& centre, double radius) const;
  void insert(const Vec3& centre, double radius);

 private:
  struct Level {
    double cell_m = 0.0;        // cell edge = largest diameter admitted to this level
    double rMaxInserted = 0.0;  // largest radius inserted so far (0: level empty)
    int nx = 0, ny = 0, nz = 0;
    std::vector<int> head;  // first sphere of each cell, -1 when empty (z outermost)
  };
  int levelOf(double radius) const;
  int cellIndex(double value, double origin, double cell, int n) const;

  double xMin_, yMin_, zMin_;
  double rMax_;
  std::vector<Level> levels_;
  std::vector<Vec3> centres_;
  std::vector<double> radii_;
  std::vector<int> next_;  // linked list of spheres sharing a cell
};

}  // namespace hmadem::mix
