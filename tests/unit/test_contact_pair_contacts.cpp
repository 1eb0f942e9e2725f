// The contact table's rebuild (PairContacts::adopt): every pair that stays in the Verlet list keeps
// its history, whether its place in the list moves down, up or not at all, every new pair starts
// fresh, the touching flags follow the carried histories, and each particle's entries name its
// pairs. The histories move within one array (no second copy), so the test throws lists at it
// whose survivors shift both ways at once.

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "hmadem/contact/pair_contacts.hpp"

namespace hmadem {
namespace {

constexpr std::uint32_t kParticles = 40;

std::vector<ParticlePair> randomPairs(std::mt19937& rng, double share) {
  std::bernoulli_distribution keep(share);
  std::vector<ParticlePair> pairs;
  for (std::uint32_t i = 0; i < kParticles; ++i) {
    for (std::uint32_t j = i + 1; j < kParticles; ++j) {
      if (keep(rng)) pairs.push_back({i, j});
    }
  }
  return pairs;
}

// A history that names its pair, so that a carried history can be checked for its owner.
ContactHistory historyOf(const ParticlePair& pair, std::uint32_t rebuild) {
  ContactHistory h;
  h.normalForce = 1000.0 * pair.i + pair.j;
  h.overlap = static_cast<double>(rebuild);
  h.shearForce = Vec3(pair.i, pair.j, rebuild);
  h.active = (pair.i + pair.j) % 3 == 0 ? 0u : 1u;
  return h;
}

TEST(PairContacts, ARebuildCarriesEveryStayingPairsHistoryAndStartsNewOnesFresh) {
  std::mt19937 rng(7);
  PairContacts contacts;
  std::map<std::pair<std::uint32_t, std::uint32_t>, std::uint32_t> writtenAt;  // pair → rebuild
  // Shares that make the list grow, shrink and churn from one rebuild to the next.
  const std::vector<double> shares{0.2, 0.5, 0.1, 0.4, 0.4, 0.05, 0.6, 0.3};
  for (std::uint32_t rebuild = 0; rebuild < shares.size(); ++rebuild) {
    std::vector<ParticlePair> next = randomPairs(rng, shares[rebuild]);
    const std::vector<ParticlePair> expected = next;
    const std::set<std::pair<std::uint32_t, std::uint32_t>> before = [&] {
      std::set<std::pair<std::uint32_t, std::uint32_t>> s;
      for (const ParticlePair& p : contacts.pairs()) s.insert({p.i, p.j});
      return s;
    }();
    contacts.adopt(std::move(next), kParticles);
    ASSERT_EQ(contacts.pairs(), expected);
    ASSERT_EQ(contacts.history().size(), expected.size());
    ASSERT_EQ(contacts.touchingFlags().size(), expected.size());
    ASSERT_EQ(contacts.results().size(), expected.size());
    std::size_t carried = 0;
    for (std::size_t k = 0; k < expected.size(); ++k) {
      const ParticlePair& pair = expected[k];
      const ContactHistory& h = contacts.history()[k];
      if (before.count({pair.i, pair.j}) != 0) {
        ++carried;
        const std::uint32_t at = writtenAt.at({pair.i, pair.j});
        const ContactHistory want = historyOf(pair, at);
        EXPECT_EQ(h.normalForce, want.normalForce) << pair.i << "-" << pair.j;
        EXPECT_EQ(h.overlap, want.overlap) << pair.i << "-" << pair.j;
        EXPECT_EQ(h.shearForce, want.shearForce) << pair.i << "-" << pair.j;
        EXPECT_EQ(contacts.touchingFlags()[k], want.active != 0 ? 1 : 0);
      } else {
        EXPECT_EQ(h.normalForce, 0.0);
        EXPECT_EQ(h.overlap, 0.0);
        EXPECT_EQ(h.shearForce, Vec3::Zero());
        EXPECT_EQ(h.active, 0u);
        EXPECT_EQ(contacts.touchingFlags()[k], 0);
      }
    }
    if (rebuild > 0) {
      EXPECT_GT(carried, 0u) << "rebuild " << rebuild << " carried nothing";
    }
    // Each particle's entries: exactly its pairs, in list order, with the side it is on.
    for (std::uint32_t p = 0; p < kParticles; ++p) {
      std::vector<std::uint32_t> want;
      for (std::uint32_t k = 0; k < expected.size(); ++k) {
        if (expected[k].i == p) want.push_back(2 * k);
        if (expected[k].j == p) want.push_back(2 * k + 1);
      }
      std::vector<std::uint32_t> got;
      for (std::uint32_t e = contacts.entryBegin(p); e < contacts.entryEnd(p); ++e) {
        got.push_back(contacts.entry(e));
      }
      EXPECT_EQ(got, want) << "particle " << p;
    }
    // The step writes this rebuild's histories (new ones too), to be carried by the next.
    for (std::size_t k = 0; k < expected.size(); ++k) {
      contacts.history()[k] = historyOf(expected[k], rebuild);
      writtenAt[{expected[k].i, expected[k].j}] = rebuild;
    }
  }
}

TEST(PairContacts, SurvivorsThatMoveDownStayAndMoveUpInOneRebuildKeepTheirHistories) {
  // Old list: (0, 2), (0, 4), …, (0, 40) at places 0–19. New list: the first five dropped, and
  // every odd partner from 21 to 39 added between the even ones above 20. So (0, 12) moves from
  // place 5 to 0, (0, 30) stays at 14 and (0, 40) moves from 19 to 24.
  PairContacts contacts;
  std::vector<ParticlePair> first;
  for (std::uint32_t j = 2; j <= 40; j += 2) first.push_back({0, j});
  contacts.adopt(std::vector<ParticlePair>(first), 41);
  for (std::size_t k = 0; k < first.size(); ++k) contacts.history()[k] = historyOf(first[k], 1);
  std::vector<ParticlePair> second;
  for (std::uint32_t j = 12; j <= 20; j += 2) second.push_back({0, j});
  for (std::uint32_t j = 21; j <= 40; ++j) second.push_back({0, j});
  contacts.adopt(std::vector<ParticlePair>(second), 41);
  ASSERT_EQ(contacts.pairs(), second);
  EXPECT_EQ(contacts.pairs()[0], (ParticlePair{0, 12}));
  EXPECT_EQ(contacts.pairs()[14], (ParticlePair{0, 30}));
  EXPECT_EQ(contacts.pairs()[24], (ParticlePair{0, 40}));
  for (std::size_t k = 0; k < second.size(); ++k) {
    const ParticlePair& pair = second[k];
    const bool carried = pair.j % 2 == 0;
    const ContactHistory want = carried ? historyOf(pair, 1) : ContactHistory{};
    EXPECT_EQ(contacts.history()[k].normalForce, want.normalForce) << pair.i << "-" << pair.j;
    EXPECT_EQ(contacts.history()[k].shearForce, want.shearForce) << pair.i << "-" << pair.j;
    EXPECT_EQ(contacts.history()[k].active, want.active) << pair.i << "-" << pair.j;
  }
}

}  // namespace
}  // namespace hmadem
