#pragma once
// The particle–particle contact table: the Verlet pairs with their carried history and the force
// each pair produced this step. Each particle gathers its pairs' forces in pair order through a
// compressed per-particle index (on one thread the pair kernel sums them in that same order,
// contact_kernels.hpp), so no two threads ever write the same particle (no atomics) and the sums
// are the same for any thread count.

#include <cstdint>
#include <vector>

#include "hmadem/contact/contact_geometry.hpp"
#include "hmadem/core/state_archive.hpp"
#include "hmadem/neighbor/verlet_grid.hpp"

namespace hmadem {

// What one pair did this step. 64 bytes.
struct PairContactResult {
  Vec3 force = Vec3::Zero();   // on particle i (particle j gets −force)
  Vec3 moment = Vec3::Zero();  // −n × f_t; torque on i is armI·moment, on j armJ·moment
  double armI = 0.0;           // distance from centre i to the contact point (R_i − δ/2)
  double armJ = 0.0;
};

class PairContacts {
 public:
  // Takes a freshly built sorted pair list, carrying over the history of pairs it already had
  // (moved within the one history array: a rebuild never holds two histories of a pair).
  // `pairs` is left holding the previous list, whose buffer the next build reuses (no
  // allocation in a rebuild once the buffers have grown).
  void adopt(std::vector<ParticlePair>&& pairs, std::size_t particleCount);

  std::size_t size() const { return pairs_.size(); }
  const std::vector<ParticlePair>& pairs() const { return pairs_; }
  std::vector<ContactHistory>& history() { return history_; }
  const std::vector<ContactHistory>& history() const { return history_; }
  // Each pair's force and moment, written by the several-thread (gather) step only: a one-thread
  // step sums them into the particles at once and leaves these as they were, but zeroes a pair's
  // when it separates. Read a pair force from the particles' sums on one thread.
  std::vector<PairContactResult>& results() { return results_; }
  const std::vector<PairContactResult>& results() const { return results_; }
  // 1 where the pair may have a nonzero result (it touched at the last force computation; after
  // a rebuild, history().active), one byte a pair: the force kernel reads this array, not the
  // 104-byte history, of a pair that stays apart. (The gather does not skip on it: that branch,
  // taken at random, cost more than the 64-byte read it saved.)
  std::vector<std::uint8_t>& touchingFlags() { return touching_; }
  const std::vector<std::uint8_t>& touchingFlags() const { return touching_; }
  // Pair entries of particle p: values are 2·pair + side (side 0: p is i, 1: p is j).
  std::uint32_t entryBegin(std::size_t p) const { return start_[p]; }
  std::uint32_t entryEnd(std::size_t p) const { return start_[p + 1]; }
  std::uint32_t entry(std::uint32_t k) const { return entries_[k]; }
  // Pairs in contact at the last force computation.
  std::size_t touching() const;
  // Saves or restores the table (pairs, histories, this step's results, the per-particle
  // index); the spare buffers are scratch.
  void persist(StateArchive& archive) {
    archive.array(pairs_);
    archive.array(history_);
    archive.array(results_);
    archive.array(touching_);
    archive.array(start_);
    archive.array(entries_);
  }

 private:
  std::vector<ParticlePair> pairs_;
  std::vector<ContactHistory> history_;
  std::vector<PairContactResult> results_;
  std::vector<std::uint8_t> touching_;
  std::vector<std::uint32_t> start_;
  std::vector<std::uint32_t> entries_;
  std::vector<std::uint32_t> source_;  // at a rebuild: each new pair's old position
  std::vector<std::uint32_t> fill_;
};

}  // namespace hmadem
