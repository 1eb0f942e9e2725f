// The coated-stone contact (issue 13) through the engine's own step with two particles, the
// protocol of `hmadem verify-contact --film-thickness-um`: creep to saturation against its closed
// form, today's Burgers creep while the film is thick, relaxation at a fixed compression.

#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "hmadem/contact/coated_stone_law.hpp"
#include "hmadem/verification/burgers_load_response.hpp"
#include "hmadem/verification/contact_verification.hpp"

namespace hmadem {
namespace {

// K_k = K_m = 1.2e8 N/m, C_k = C_m = 3e8 N·s/m, R = 1 (fig. 2.7).
const rheology::BurgersParameters kDocumentCase{1.2e8, 3e8, 1.2e8, 3e8};

verification::ContactVerificationResult creepWithFilm(double thickness_m, double residual_m,
                                                      std::optional<double> duration = {}) {
  verification::ContactVerificationRequest r;
  r.test = verification::VerificationTest::Creep;
  r.contact = kDocumentCase;
  r.filmThickness_m = thickness_m;
  r.filmResidual_m = residual_m;
  r.duration_s = duration;
  return verification::runContactVerification(verification::resolve(r));
}

TEST(CoatedStone, CreepSaturatesAtTheSqueezableFilmAsTheClosedFormSays) {
  // F = 1.2e5 N: elastic 1 mm + Kelvin 1 mm, squeezable film a = 2(2 − 0.5) mm = 3 mm.
  const auto out = creepWithFilm(2e-3, 0.5e-3);
  EXPECT_LT(out.maxRelativeError, 1e-3);  // filmCreepCompression, every step of the run
  const double a = 3e-3;
  const double last = out.samples.back().simulated;
  EXPECT_LT(last, a);         // the stones never bear: the creep stops short of them
  EXPECT_GT(last, 0.99 * a);  // five saturation times C_m·a/F (7.5 s each) in the default run
  // The creep stops: the last fifth of the run adds under 1 % of what the first fifth did.
  const auto& s = out.samples;
  const std::size_t fifth = s.size() / 5;
  const double early = s[fifth].simulated - s.front().simulated;
  const double late = s.back().simulated - s[s.size() - 1 - fifth].simulated;
  EXPECT_LT(late, 0.01 * early);
}

TEST(CoatedStone, ThickFilmIsTodaysBurgersCreep) {
  // 10 m of film against ~12 mm of creep: less than 0.1 % of the film used, so eq. 3.5 holds to
  // that (the fluidity is 1 − δ_f/a).
  const auto out = creepWithFilm(10.0, 0.0, 25.0);
  double worst = 0.0;
  for (const auto& sample : out.samples) {
    const double burgers = verification::creepOverlap(kDocumentCase, 1.2e5, sample.time_s);
    worst = std::max(worst, std::abs(sample.simulated - burgers) / burgers);
  }
  EXPECT_LT(worst, 1e-3);
}

TEST(CoatedStone, RelaxationAtAFixedCompressionHasTheFilmsViscosity) {
  verification::ContactVerificationRequest r;
  r.test = verification::VerificationTest::Relaxation;
  r.contact = kDocumentCase;
  r.filmThickness_m = 1e-3;  // a = 2 mm, u0 = 1 mm: the dashpot at half its fluidity
  r.overlap_m = 1e-3;
  const auto out = verification::runContactVerification(verification::resolve(r));
  EXPECT_LT(out.maxRelativeError, 0.005);  // the 0.5 % of the film-free relaxation check
}

}  // namespace
}  // namespace hmadem
