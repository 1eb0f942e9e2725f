#include "hmadem/contact/wall_contacts.hpp"

namespace hmadem {

void WallContacts::adopt(std::vector<WallCandidate>&& candidates, std::size_t particleCount) {
  std::vector<std::array<WallSlot, kWallSlots>> slots(candidates.size());
  std::size_t old = 0;
  for (std::size_t k = 0; k < candidates.size(); ++k) {
    while (old < candidates_.size() && candidates_[old] < candidates[k]) ++old;
    if (old < candidates_.size() && candidates_[old] == candidates[k]) slots[k] = slots_[old];
  }
  candidates_ = std::move(candidates);
  slots_ = std::move(slots);
  start_.assign(particleCount + 1, 0);
  for (const WallCandidate& c : candidates_) ++start_[c.particle + 1];
  for (std::size_t p = 0; p < particleCount; ++p) start_[p + 1] += start_[p];
}

std::size_t WallContacts::touching() const {
  std::size_t count = 0;
  for (const auto& slots : slots_) {
    for (const WallSlot& s : slots) count += s.used;
  }
  return count;
}

}  // namespace hmadem
