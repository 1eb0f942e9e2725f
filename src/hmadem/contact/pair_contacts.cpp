#include "hmadem/contact/pair_contacts.hpp"

namespace hmadem {

void PairContacts::adopt(std::vector<ParticlePair>&& pairs, std::size_t particleCount) {
  // Both lists are sorted by (i, j): one merge carries every surviving contact's history.
  std::vector<ContactHistory>& history = spareHistory_;
  history.assign(pairs.size(), ContactHistory{});
  touching_.assign(pairs.size(), 0);
  std::size_t old = 0;
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    while (old < pairs_.size() && pairs_[old] < pairs[k]) ++old;
    if (old < pairs_.size() && pairs_[old] == pairs[k]) {
      history[k] = history_[old];
      touching_[k] = history[k].active != 0 ? 1 : 0;
    }
  }
  pairs_.swap(pairs);
  history_.swap(history);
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
