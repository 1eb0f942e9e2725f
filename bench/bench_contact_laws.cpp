// Cost of one contact-law evaluation, Burgers (table 3.1 Superpave 150 °C, continuum form scaled
// by R_a + R_b) beside the linear spring–dashpot law, on the same 100,000 touching contacts with
// carried history (issue 3 item 5: a Burgers contact may cost at most 1.5× a linear one). Only the
// law is timed — narrow phase, gathering and integration are common to both and sit in the
// dense-cylinder benchmark. CoatedStoneLawCost (issue 13: at most 1.3× the Burgers law): the same
// contacts through a 12 µm binder film on each stone, a quarter of them with the stones bearing.
//   build/release/bench/bench_contact_laws

#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "hmadem/contact/burgers_law.hpp"
#include "hmadem/contact/coated_stone_law.hpp"
#include "hmadem/contact/linear_law.hpp"

namespace {

using namespace hmadem;

constexpr std::size_t kContacts = 100000;
constexpr double kDt = 2e-5;

// Contacts of a dense packing of 4.75–12.5 mm spheres: overlaps of a few µm, slow sliding.
std::vector<ContactGeometry> contacts() {
  std::mt19937_64 rng(2026);
  std::uniform_real_distribution<double> u(-1.0, 1.0), radius(2.375e-3, 6.25e-3);
  std::vector<ContactGeometry> out(kContacts);
  for (ContactGeometry& g : out) {
    g.normal = Vec3(u(rng), u(rng), u(rng)).normalized();
    g.overlap = 5e-6 * (1.5 + u(rng));
    g.relativeVelocity = 1e-3 * Vec3(u(rng), u(rng), u(rng));
    const double ra = radius(rng), rb = radius(rng);
    g.sumRadii = ra + rb;
    g.effectiveRadius = ra * rb / (ra + rb);
    g.effectiveMass = 2650.0 * 4.0 / 3.0 * 3.14159 * ra * ra * ra / 2.0;
  }
  return out;
}

template <class Law>
void lawCost(benchmark::State& state, const Law& law, double film = 0.0) {
  std::vector<ContactGeometry> g = contacts();
  for (ContactGeometry& c : g) {  // stones 7.5 µm apart to 2.5 µm into each other
    c.film = film;
    if (film > 0.0) c.overlap -= 2.0 * 5e-6;
  }
  std::vector<ContactHistory> h(kContacts);
  std::vector<ContactForce> f(kContacts);
  for (std::size_t k = 0; k < kContacts; ++k) f[k] = law.force(g[k], h[k], kDt);  // not new
  std::size_t step = 0;
  for (auto _ : state) {
    // A small signed overlap change each step so that every branch stays live.
    const double du = ((step++ & 1u) ? 1e-9 : -1e-9);
    for (std::size_t k = 0; k < kContacts; ++k) {
      g[k].overlap += du;
      f[k] = law.force(g[k], h[k], kDt);
    }
    benchmark::DoNotOptimize(f.data());
    benchmark::ClobberMemory();
  }
  state.counters["contacts_per_s"] =
      benchmark::Counter(static_cast<double>(kContacts) * static_cast<double>(state.iterations()),
                         benchmark::Counter::kIsRate);
}

void LinearLawCost(benchmark::State& state) {
  lawCost(state, LinearLaw(LinearLawParameters{}));
}
void BurgersLawCost(benchmark::State& state) {
  lawCost(state, BurgersLaw(BurgersLawParameters{}));
}

void CoatedStoneLawCost(benchmark::State& state) {
  const double t = 12e-6;
  lawCost(state, CoatedStoneLaw(BurgersLawParameters{}, {t, 0.0}, StoneCoreParameters{}), 2.0 * t);
}

BENCHMARK(LinearLawCost)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BurgersLawCost)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(CoatedStoneLawCost)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
