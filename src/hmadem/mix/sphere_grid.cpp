#include "hmadem/mix/sphere_grid.hpp"

#include <algorithm>
#include <cmath>

namespace hmadem::mix {

namespace {
// A 4096:1 radius ratio needs 12 levels; smaller spheres share the last level (still correct,
// only slower).
constexpr int kMaxLevels = 13;
}  // namespace

SphereGrid::SphereGrid(double xMin, double xMax, double yMin, double yMax, double zMin,
                       const std::vector<double>& radii)
    : xMin_(xMin), yMin_(yMin), zMin_(zMin) {
  rMax_ = radii.empty() ? 1.0 : *std::max_element(radii.begin(), radii.end());
  const double rMin = radii.empty() ? rMax_ : *std::min_element(radii.begin(), radii.end());
  const int count = std::min(kMaxLevels, 1 + static_cast<int>(std::floor(std::log2(rMax_ / rMin))));
  levels_.resize(static_cast<std::size_t>(std::max(count, 1)));
  for (std::size_t l = 0; l < levels_.size(); ++l) {
    Level& level = levels_[l];
    level.cell_m = 2.0 * rMax_ * std::ldexp(1.0, -static_cast<int>(l));
    level.nx = 1 + static_cast<int>(std::floor((xMax - xMin) / level.cell_m));
    level.ny = 1 + static_cast<int>(std::floor((yMax - yMin) / level.cell_m));
  }
  centres_.reserve(radii.size());
  radii_.reserve(radii.size());
  next_.reserve(radii.size());
}

int SphereGrid::levelOf(double radius) const {
  // Level l admits radii in (rMax/2^(l+1), rMax/2^l]; the last level takes everything smaller.
  int l = 0;
  const int last = static_cast<int>(levels_.size()) - 1;
  while (l < last && radius <= rMax_ * std::ldexp(1.0, -(l + 1))) ++l;
  return l;
}

int SphereGrid::cellIndex(double value, double origin, double cell, int n) const {
  const double i = std::floor((value - origin) / cell);
  return static_cast<int>(std::clamp(i, 0.0, static_cast<double>(n - 1)));
}

bool SphereGrid::overlapsAny(const Vec3& centre, double radius) const {
  for (const Level& level : levels_) {
    if (level.rMaxInserted <= 0.0 || level.nz == 0) continue;
    const double reach = radius + level.rMaxInserted;
    const double zLow = std::floor((centre.z() - reach - zMin_) / level.cell_m);
    if (zLow > static_cast<double>(level.nz - 1)) continue;
    const int x0 = cellIndex(centre.x() - reach, xMin_, level.cell_m, level.nx);
    const int x1 = cellIndex(centre.x() + reach, xMin_, level.cell_m, level.nx);
    const int y0 = cellIndex(centre.y() - reach, yMin_, level.cell_m, level.ny);
    const int y1 = cellIndex(centre.y() + reach, yMin_, level.cell_m, level.ny);
    const int z0 = cellIndex(centre.z() - reach, zMin_, level.cell_m, level.nz);
    const int z1 = cellIndex(centre.z() + reach, zMin_, level.cell_m, level.nz);
    for (int iz = z0; iz <= z1; ++iz) {
      for (int iy = y0; iy <= y1; ++iy) {
        for (int ix = x0; ix <= x1; ++ix) {
          const std::size_t cell = static_cast<std::size_t>((iz * level.ny + iy) * level.nx + ix);
          for (int j = level.head[cell]; j >= 0; j = next_[static_cast<std::size_t>(j)]) {
            const double contact = radius + radii_[static_cast<std::size_t>(j)];
            if ((centres_[static_cast<std::size_t>(j)] - centre).squaredNorm() < contact * contact)
              return true;
          }
        }
      }
    }
  }
  return false;
}

void SphereGrid::insert(const Vec3& centre, double radius) {
  Level& level = levels_[static_cast<std::size_t>(levelOf(radius))];
  const int iz = std::max(0, static_cast<int>(std::floor((centre.z() - zMin_) / level.cell_m)));
  if (iz >= level.nz) {  // grow upward: z is the outermost index, so existing cells keep theirs
    level.nz = iz + 1;
    level.head.resize(static_cast<std::size_t>(level.nz * level.ny * level.nx), -1);
  }
  const int ix = cellIndex(centre.x(), xMin_, level.cell_m, level.nx);
  const int iy = cellIndex(centre.y(), yMin_, level.cell_m, level.ny);
  const std::size_t cell = static_cast<std::size_t>((iz * level.ny + iy) * level.nx + ix);
  const int id = static_cast<int>(centres_.size());
  centres_.push_back(centre);
  radii_.push_back(radius);
  next_.push_back(level.head[cell]);
  level.head[cell] = id;
  level.rMaxInserted = std::max(level.rMaxInserted, radius);
}

}  // namespace hmadem::mix
