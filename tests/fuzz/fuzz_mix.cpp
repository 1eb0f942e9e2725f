// Fuzz harness: a mix file (docs/formats/mix.md), read as `hmadem mix` reads it.

#include "fuzz_support.hpp"
#include "hmadem/mix/mix_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = hmadem::fuzz::writeInput(data, size, "mix.toml");
  hmadem::fuzz::expectCleanOutcome(path, [&] { hmadem::mix::readMixFile(path); });
  return 0;
}
