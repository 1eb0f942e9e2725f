#include "hmadem/contact/pair_contacts.hpp"

namespace hmadem {

namespace {
constexpr std::uint32_t kNewPair = 0xffffffffu;
}

void PairContacts::adopt(std::vector<ParticlePair>&& pairs, std::size_t particleCount) {
  // Both lists are sorted by (i, j): one merge finds, for each new pair, the old position of its
  // history (kNewPair: a pair that was not in the list).
  source_.assign(pairs.size(), kNewPair);
  std::size_t old = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    while (old < pairs_.size() && pairs_[old] < pairs[k]) ++old;
    if (old < pairs_.size() && pairs_[old] == pairs[k])
      source_[k] = static_cast<std::uint32_t>(old);
  }
  // The histories move within their own array, so a rebuild holds one history a pair, not two.
  // `source_` increases with k, so a history that moves to a lower place (source ≥ k) never
  // overwrites one that has still to move if those moves go in increasing k, and one that moves
  // up (source < k) never does if they go in decreasing k; new pairs are written last.
  const std::size_t count = pairs.size();
  if (count > history_.capacity()) history_.reserve(count + count / 32);  // not twice, as resize
  if (count > history_.size()) history_.resize(count);
  for (std::size_t k = 0; k < count; ++k) {
    if (source_[k] != kNewPair && source_[k] > k) history_[k] = history_[source_[k]];
  }
  for (std::size_t k = count; k-- > 0;) {
    if (source_[k] != kNewPair && source_[k] < k) history_[k] = history_[source_[k]];
  }
  history_.resize(count);
  touching_.assign(count, 0);
  for (std::size_t k = 0; k < count; ++k) {
    if (source_[k] == kNewPair) {
      history_[k] = ContactHistory{};
    } else {
      touching_[k] = history_[k].active != 0 ? 1 : 0;
    }
  }
  pairs_.swap(pairs);
  results_.assign(pairs_.size(), PairContactResult{});

  start_.assign(particleCount + 1, 0);
  for (const ParticlePair& pair : pairs_) {
    ++start_[pair.i + 1];
    ++start_[pair.j + 1];
  }
  for (std::size_t p = 0; p < particleCount; ++p) start_[p + 1] += start_[p];
  entries_.resize(2 * pairs_.size());
  fill_.assign(start_.begin(), start_.end() - 1);
  auto& fill = fill_;
  for (std::uint32_t k = 0; k < pairs_.size(); ++k) {
    entries_[fill[pairs_[k].i]++] = 2 * k;
    entries_[fill[pairs_[k].j]++] = 2 * k + 1;
  }
}

std::size_t PairContacts::touching() const {
  std::size_t count = 0;
  for (const ContactHistory& h : history_) count += h.active;
  return count;
}

}  // namespace hmadem
