// Fuzz harness: a scenario file with `--set` overrides, read and checked the way `hmadem run`
// does before any work (protocol/run_scenario.cpp: scene, settle, then the protocol's own keys,
// then finish() for unknown keys). The input is the scenario text; lines after a line "%%" are
// `--set` overrides, one a line.

#include <string>
#include <vector>

#include "fuzz_support.hpp"
#include "hmadem/io/scenario_reader.hpp"
#include "hmadem/protocol/kneading_definition.hpp"
#include "hmadem/protocol/settle_stage.hpp"
#include "hmadem/protocol/sgc_definition.hpp"
#include "hmadem/protocol/vibratory_definition.hpp"
#include "hmadem/specimen/scenario_setup.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hmadem;
  const std::string text(reinterpret_cast<const char*>(data), size);
  const std::size_t split = text.find("\n%%\n");
  std::vector<std::string> overrides;
  if (split != std::string::npos) {
    std::size_t at = split + 4;
    while (at <= text.size()) {
      const std::size_t end = std::min(text.find('\n', at), text.size());
      if (end > at) overrides.push_back(text.substr(at, end - at));
      at = end + 1;
    }
  }
  const std::size_t scenarioSize = split == std::string::npos ? size : split + 1;
  const std::string path = fuzz::writeInput(data, scenarioSize, "scenario.toml");
  fuzz::expectCleanOutcome(path, [&] {
    io::ScenarioReader reader = io::ScenarioReader::fromFile(path, overrides);
    const std::string protocol =
        reader.choice("scenario.protocol", {"settle", "sgc", "vibratory", "kneading"});
    reader.text("scenario.title", "");
    const specimen::SceneDefinition scene = specimen::readSceneDefinition(reader);
    protocol::readSettle(reader);
    if (protocol == "sgc") {
      const protocol::SgcDefinition sgc = protocol::readSgc(reader, scene);
      reader.finish();
      if (!sgc.explicitMassScale) protocol::automaticMassScale(sgc, scene);
    } else if (protocol == "vibratory") {
      protocol::readVibratory(reader, scene);
      reader.finish();
    } else if (protocol == "kneading") {
      protocol::readKneading(reader, scene);
      reader.finish();
    } else {
      reader.finish();
    }
  });
  return 0;
}
