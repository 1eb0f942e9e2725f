#pragma once
// What the fuzz harnesses (tests/fuzz/fuzz_*.cpp, issue 17 item 2) share. Each harness feeds one
// reader the bytes libFuzzer made, written to a file in a scratch workspace that holds a copy of
// examples/ (so that a scenario's `mix.file = "mixes/ca-0.7.toml"` or a plan's base scenario
// resolve as they do for the seeds). The contract of every reader: it returns, or throws an
// InputError whose message names the input file; anything else (another exception, a crash, a
// sanitizer report, a hang) is a finding and aborts.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "hmadem/core/error.hpp"

namespace hmadem::fuzz {

// The scratch workspace of this process (created with a copy of examples/ on first use).
const std::string& workspace();

// Writes `size` bytes to workspace()/`name` and returns its path.
std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& name);

// Runs `read` on the input at `path`; an InputError must name the input or another file of the
// workspace (a mix file the scenario names, a base scenario of a plan).
template <typename Read>
void expectCleanOutcome(const std::string& path, Read read) {
  try {
    read();
  } catch (const InputError& e) {
    const std::string what = e.what();
    const bool namesAFile = !e.context().file.empty() ||
                            what.find(workspace()) != std::string::npos ||
                            what.find(path) != std::string::npos;
    if (what.empty() || !namesAFile) {
      std::fprintf(stderr, "InputError that names no file: '%s'\n", what.c_str());
      std::abort();
    }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "not an InputError: %s\n", e.what());
    std::abort();
  }
}

}  // namespace hmadem::fuzz
