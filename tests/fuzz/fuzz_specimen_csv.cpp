// Fuzz harness: a specimen CSV (x_mm, y_mm, z_mm, radius_mm), as `hmadem voids --specimen` and
// `hmadem study` read it.

#include "fuzz_support.hpp"
#include "hmadem/io/run_folder.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = hmadem::fuzz::writeInput(data, size, "specimen.csv");
  hmadem::fuzz::expectCleanOutcome(path, [&] { hmadem::io::readSpecimenCsv(path); });
  return 0;
}
