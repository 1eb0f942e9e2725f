#pragma once
// Two scenario keys that must be in order (sgc.n_ini <= sgc.n_des, settle.min_time_s <=
// settle.max_time_s, particles.diameter_min_mm <= particles.diameter_max_mm). Checked after both
// are read, so the message names the pair and both values ("n_ini 30 must not exceed n_des 2") and
// blames the key the user changed with --set, not the one the file holds (issue 15).

#include <string>

#include "hmadem/io/scenario_reader.hpp"

namespace hmadem::io {

// Throws InputError when low > high: on `highKey` when only it came from --set, else on `lowKey`.
void requireOrder(const ScenarioReader& reader, const std::string& lowKey, double low,
                  const std::string& highKey, double high);

}  // namespace hmadem::io
