#pragma once
// summary.json and other JSON files: written whole or not at all (a temporary file in the same
// folder, then a rename), so a crash never leaves half a summary for a script to trip over.

#include <cstdint>
#include <string>

#include <nlohmann/json.hpp>

namespace hmadem::io {

// The keys summary.json has at least (DESIGN.md "Interfaces"; docs/formats/outputs.md).
struct RunSummary {
  std::string protocol;  // "settle", "sgc", "vibratory", "kneading", ...
  std::int64_t particles = 0;
  std::int64_t steps = 0;
  double wall_seconds = 0.0;
  struct Final {
    double height_mm = 0.0;
    double air_voids_pct = 0.0;
    double gmm_pct = 0.0;
    double cycle = 0.0;
  } final;
};

// A cycle count as JSON: an integer when whole (20), else the number (20.5).
nlohmann::json cycleJson(double cycle);

// The contract object, with particle_steps_per_second = particles * steps / wall_seconds
// (null when no time was measured). Callers add their own keys to the result.
nlohmann::json toJson(const RunSummary& summary);

// Writes `value` pretty-printed (2-space indent, trailing newline) to `path` atomically.
// NaN and infinite numbers become null (JSON has no NaN). Throws std::runtime_error on failure.
void writeJsonFile(const std::string& path, const nlohmann::json& value);

// Reads a JSON file; throws InputError naming the file (and line) when it is missing or broken.
nlohmann::json readJsonFile(const std::string& path);

}  // namespace hmadem::io
