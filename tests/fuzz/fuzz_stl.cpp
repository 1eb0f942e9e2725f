// Fuzz harness: an STL mold or funnel, ASCII or binary (told apart by content), read into a
// triangle mesh in millimetres.

#include "fuzz_support.hpp"
#include "hmadem/geometry/stl_reader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = hmadem::fuzz::writeInput(data, size, "mesh.stl");
  hmadem::fuzz::expectCleanOutcome(path, [&] { hmadem::readStl(path, 1e-3); });
  return 0;
}
