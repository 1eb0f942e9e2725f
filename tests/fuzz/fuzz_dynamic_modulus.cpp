// Fuzz harness: dynamic modulus data (DATA.csv of `hmadem fit-burgers`), read and checked as the
// command does before it fits.

#include "fuzz_support.hpp"
#include "hmadem/io/dynamic_modulus_csv.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hmadem;
  const std::string path = fuzz::writeInput(data, size, "modulus.csv");
  fuzz::expectCleanOutcome(path, [&] {
    const rheology::DynamicModulusData d = io::readDynamicModulusCsv(path);
    rheology::checkDynamicModulusData(d);
  });
  return 0;
}
