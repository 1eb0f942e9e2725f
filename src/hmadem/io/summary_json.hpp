#pragma once
// summary.json and other JSON files: written whole or not at all (a temporary file in the same
// folder, then a rename), so a crash never leaves half a summary for a script to trip over.

#include <string>

#include <nlohmann/json.hpp>

namespace hmadem::io {

// Writes `value` pretty-printed (2-space indent, trailing newline) to `path` atomically.
// NaN and infinite numbers become null (JSON has no NaN). Throws std::runtime_error on failure.
void writeJsonFile(const std::string& path, const nlohmann::json& value);

// Reads a JSON file; throws InputError naming the file (and line) when it is missing or broken.
nlohmann::json readJsonFile(const std::string& path);

}  // namespace hmadem::io
