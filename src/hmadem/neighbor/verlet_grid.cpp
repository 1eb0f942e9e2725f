#include "hmadem/neighbor/verlet_grid.hpp"

#include <omp.h>

#include <algorithm>
#include <bit>
#include <cmath>

#include "hmadem/core/parallel.hpp"

namespace hmadem {
namespace {

std::int32_t cellCoordinate(double x, double cell) {
  return static_cast<std::int32_t>(std::floor(x / cell));
}

}  // namespace

std::uint32_t VerletGrid::bucketOf(std::int32_t cx, std::int32_t cy, std::int32_t cz) const {
  if (dense_) {
    return static_cast<std::uint32_t>((cx - origin_.x()) + strideY_ * (cy - origin_.y()) +
                                      strideZ_ * (cz - origin_.z()));
  }
  // Teschner et al. 2003 spatial hash; the table size is a power of two.
  const auto h = (static_cast<std::uint32_t>(cx) * 73856093u) ^
                 (static_cast<std::uint32_t>(cy) * 19349663u) ^
                 (static_cast<std::uint32_t>(cz) * 83492791u);
  return h & static_cast<std::uint32_t>(bucketStart_.size() - 2);
}

void VerletGrid::chooseSizes(const std::vector<double>& radius) {
  const auto [minIt, maxIt] = std::minmax_element(radius.begin(), radius.end());
  const double rMin = radius.empty() ? 1.0 : *minIt;
  const double rMax = radius.empty() ? 1.0 : *maxIt;
  skin_ = settings_.skin_m > 0.0 ? settings_.skin_m : 0.3 * rMin;
  cell_ = settings_.cellSize_m > 0.0 ? settings_.cellSize_m
                                     : std::max(2.0 * rMin + skin_, (2.0 * rMax + skin_) / 8.0);
}

void VerletGrid::chooseBuckets(std::size_t entryCount) {
  // The dense array when it has at most 8 cells per entry (a compact packing has about 1): each
  // cell its own bucket, without hashing or collisions. A particle thrown far from the others
  // makes the box huge: then the hash, whose size follows the entries.
  Eigen::Vector3i low = Eigen::Vector3i::Zero(), high = Eigen::Vector3i::Zero();
  for (std::size_t p = 0; p < lo_.size(); ++p) {
    low = p == 0 ? lo_[p] : Eigen::Vector3i(low.cwiseMin(lo_[p]));
    high = p == 0 ? hi_[p] : Eigen::Vector3i(high.cwiseMax(hi_[p]));
  }
  const Eigen::Matrix<std::int64_t, 3, 1> span =
      (high - low).cast<std::int64_t>() + Eigen::Matrix<std::int64_t, 3, 1>::Ones();
  const std::int64_t cells = span.prod();
  dense_ = cells <= 8 * static_cast<std::int64_t>(std::max<std::size_t>(entryCount, 64));
  if (dense_) {
    origin_ = low;
    strideY_ = span.x();
    strideZ_ = span.x() * span.y();
    bucketStart_.assign(static_cast<std::size_t>(cells) + 1, 0);
  } else {
    bucketStart_.assign(std::bit_ceil(std::max<std::size_t>(2 * entryCount, 64)) + 1, 0);
  }
}

void VerletGrid::build(const std::vector<Vec3>& position, const std::vector<double>& radius,
                       std::vector<ParticlePair>& pairs, double contactReach) {
  chooseSizes(radius);
  const std::size_t n = position.size();
  const double halfSkin = 0.5 * (skin_ + contactReach);

  // Cell ranges of every particle's skin-inflated box.
  lo_.resize(n);
  hi_.resize(n);
  auto& lo = lo_;
  auto& hi = hi_;
  std::size_t entryCount = 0;
  for (std::size_t p = 0; p < n; ++p) {
    const double r = radius[p] + halfSkin;
    for (int a = 0; a < 3; ++a) {
      lo[p][a] = cellCoordinate(position[p][a] - r, cell_);
      hi[p][a] = cellCoordinate(position[p][a] + r, cell_);
    }
    const Eigen::Vector3i span = hi[p] - lo[p] + Eigen::Vector3i::Ones();
    entryCount += static_cast<std::size_t>(span.prod());
  }

  // Counting sort of entries into buckets.
  chooseBuckets(entryCount);
  const std::size_t buckets = bucketStart_.size() - 1;
  for (std::size_t p = 0; p < n; ++p) {
    for (int x = lo[p].x(); x <= hi[p].x(); ++x) {
      for (int y = lo[p].y(); y <= hi[p].y(); ++y) {
        for (int z = lo[p].z(); z <= hi[p].z(); ++z) ++bucketStart_[bucketOf(x, y, z) + 1];
      }
    }
  }
  for (std::size_t b = 0; b < buckets; ++b) bucketStart_[b + 1] += bucketStart_[b];
  entries_.resize(entryCount);
  fill_.assign(bucketStart_.begin(), bucketStart_.end() - 1);
  auto& fill = fill_;
  for (std::size_t p = 0; p < n; ++p) {
    for (int x = lo[p].x(); x <= hi[p].x(); ++x) {
      for (int y = lo[p].y(); y <= hi[p].y(); ++y) {
        for (int z = lo[p].z(); z <= hi[p].z(); ++z) {
          entries_[fill[bucketOf(x, y, z)]++] = {static_cast<std::uint32_t>(p), x, y, z};
        }
      }
    }
  }

  // Pairs, gathered per particle in index order so the list is the same for any thread count.
  const int threads = omp_get_max_threads();
  perThread_.resize(std::max<std::size_t>(perThread_.size(), static_cast<std::size_t>(threads)));
  for (auto& local : perThread_) local.clear();  // a region run on one thread fills only the first
#pragma omp parallel num_threads(threads) if (static_cast <std::ptrdiff_t>(n) > kParallelThreshold)
  {
    auto& local = perThread_[static_cast<std::size_t>(omp_get_thread_num())];
#pragma omp for schedule(static)
    for (std::size_t a = 0; a < n; ++a) {
      const std::size_t first = local.size();
      for (int x = lo[a].x(); x <= hi[a].x(); ++x) {
        for (int y = lo[a].y(); y <= hi[a].y(); ++y) {
          for (int z = lo[a].z(); z <= hi[a].z(); ++z) {
            const std::uint32_t bucket = bucketOf(x, y, z);
            for (std::uint32_t e = bucketStart_[bucket]; e < bucketStart_[bucket + 1]; ++e) {
              const Entry& entry = entries_[e];
              const std::uint32_t b = entry.particle;
              if (b <= a || entry.cx != x || entry.cy != y || entry.cz != z) continue;
              // Keep the pair only in the cell of the lower corner of the boxes' intersection.
              const Eigen::Vector3i corner = lo[a].cwiseMax(lo[b]);
              if (corner.x() != x || corner.y() != y || corner.z() != z) continue;
              const double reach = radius[a] + radius[b] + contactReach + skin_;
              if ((position[a] - position[b]).squaredNorm() < reach * reach) {
                local.push_back({static_cast<std::uint32_t>(a), b});
              }
            }
          }
        }
      }
      std::sort(local.begin() + static_cast<std::ptrdiff_t>(first), local.end());
    }
  }
  pairs.clear();
  for (int t = 0; t < threads; ++t) {
    const auto& local = perThread_[static_cast<std::size_t>(t)];
    pairs.insert(pairs.end(), local.begin(), local.end());
  }

  reference_ = position;
  built_ = true;
  ++builds_;
}

double VerletGrid::maxDisplacement(const std::vector<Vec3>& position) const {
  double maxSquared = 0.0;
  const std::size_t n = std::min(position.size(), reference_.size());
#pragma omp parallel for reduction(max           \
                                   : maxSquared) \
    schedule(static) if (static_cast <std::ptrdiff_t>(n) > kParallelThreshold)
  for (std::size_t p = 0; p < n; ++p) {
    maxSquared = std::max(maxSquared, (position[p] - reference_[p]).squaredNorm());
  }
  return std::sqrt(maxSquared);
}

}  // namespace hmadem
