#pragma once
// An aggregate gradation: sieve openings (mm, as the sieves are named) with the percent of the
// aggregate mass passing each. Between sieves, percent passing is interpolated linearly in
// log(size), the way gradation charts are drawn and read (a semi-log chart of percent passing
// against sieve size); a sphere-size sampler that spreads mass uniformly in log size inside each
// band (particle_sizes.hpp) reproduces exactly this interpolated curve.

#include <optional>
#include <string>
#include <vector>

namespace hmadem::mix {

// Superpave sieve series (AASHTO M 92 openings, mm), largest first. Bailey control sieves are
// taken from it.
inline const std::vector<double>& standardSieves_mm() {
  static const std::vector<double> sieves{75.0, 63.0, 50.0, 37.5, 25.0, 19.0, 12.5, 9.5,
                                          4.75, 2.36, 1.18, 0.6,  0.3,  0.15, 0.075};
  return sieves;
}

// The standard sieve nearest to `size_mm` on a log axis (ratio, not difference).
double nearestStandardSieve_mm(double size_mm);

// What is wrong with a gradation, when something is: the index of the offending entry and the
// key ("sieves_mm" or "passing_pct") so a file reader can point at the line.
struct GradationProblem {
  std::size_t index = 0;
  std::string key;
  std::string problem;
  std::string expected;
};
std::optional<GradationProblem> checkGradation(const std::vector<double>& sieves_mm,
                                               const std::vector<double>& passing_pct);

// Laboratory data whose largest sieve passes a little less than 100 % (a plant mix with 99.8 %
// on the 19 mm sieve): the next larger standard sieve passes all of it, so it is put in front
// with 100 % and the note saying so is returned. Only when the largest sieve passes at least
// kNearlyAllPassing_pct (less means the sieve analysis misses a size, not a grain or two) and a
// larger standard sieve exists; otherwise nothing changes and checkGradation reports it.
inline constexpr double kNearlyAllPassing_pct = 90.0;
std::optional<std::string> completeLargestSieve(std::vector<double>& sieves_mm,
                                                std::vector<double>& passing_pct);

class Gradation {
 public:
  Gradation() = default;
  // Sieves largest first. Throws InputError (key "gradation.<key>[index]") on a bad gradation.
  Gradation(std::vector<double> sieves_mm, std::vector<double> passing_pct);

  const std::vector<double>& sieves_mm() const { return sieves_; }
  const std::vector<double>& passing_pct() const { return passing_; }
  // Smallest sieve that all the aggregate passes: the maximum aggregate size (Superpave meaning).
  double maximumSize_mm() const;
  double smallestSieve_mm() const { return sieves_.back(); }
  // True when percentPassing(size_mm) is defined: sizes down to the smallest sieve.
  bool covers(double size_mm) const;
  // Percent passing a sieve of this opening: 100 above the largest sieve, log interpolation
  // between sieves; a size below the smallest sieve is a programming error (std::domain_error).
  double percentPassing(double size_mm) const;

 private:
  std::vector<double> sieves_;
  std::vector<double> passing_;
};

}  // namespace hmadem::mix
