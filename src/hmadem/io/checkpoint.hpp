#pragma once
// The checkpoint file of a run folder (run_folder.hpp, kCheckpointFile): the one owner of its
// format. A fixed header (magic "HMADEMCK", format version, byte-order mark, payload length,
// FNV-1a hash of the payload), then the payload: what the run was started with (the scenario
// file's text and its --set overrides, to refuse a resume of another scenario), the step and time
// it was taken at, and the run's state as the persist functions wrote it (core/state_archive.hpp).
// Written atomically: a temporary file beside it, flushed and fsync'ed, then renamed over the
// previous checkpoint, which stays whole until the new one is.

#include <cstdint>
#include <string>
#include <vector>

namespace hmadem::io {

// 2: every input file, not the mix alone; 3: the SGC tally carries the mastic's pore pressure
// (session 6); 4: the kneading pass measures carry each plate's loaded height (session 13)
inline constexpr std::uint32_t kCheckpointVersion = 4;

// A file the scenario reads besides itself: the [mix] file, a clump template.
struct InputFile {
  std::string key;   // the scenario key that names it ("mix.file", "particles.shape_file")
  std::string path;  // as the key gives it (for messages)
  std::string text;  // its bytes
};

// What a run was started with.
struct RunIdentity {
  std::string scenarioFile;            // as given on the command line (for messages)
  std::string scenarioText;            // the file's bytes
  std::vector<std::string> overrides;  // --set section.key=value, in order
  std::vector<InputFile> inputs;       // in the order the scenario names them
};

struct Checkpoint {
  RunIdentity identity;
  std::uint64_t step = 0;
  double time_s = 0.0;
  std::vector<std::uint8_t> state;  // the persist functions' bytes
};

// Writes `checkpoint` to `path` atomically; throws std::runtime_error naming the file when the
// disk refuses (the previous checkpoint is then left as it was).
void writeCheckpoint(const std::string& path, const Checkpoint& checkpoint);

// Reads `path`; throws InputError naming the file for a missing, foreign, older or newer,
// truncated or corrupted file.
Checkpoint readCheckpoint(const std::string& path);

// What differs between the identity a run folder recorded and the one given now, in words
// ("--set settle.max_time_s=0.5 was not given ..."), or "" when they are the same.
std::string identityChange(const RunIdentity& recorded, const RunIdentity& now);

}  // namespace hmadem::io
