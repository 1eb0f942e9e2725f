// Fuzz harness: a clump template CSV (x, y, z, r), read, centred, turned to its principal axes and
// scaled (io/clump_template_file.hpp).

#include "fuzz_support.hpp"
#include "hmadem/io/clump_template_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = hmadem::fuzz::writeInput(data, size, "clump.csv");
  hmadem::fuzz::expectCleanOutcome(path, [&] { hmadem::io::readClumpShape(path); });
  return 0;
}
