#include "hmadem/protocol/scenario_check.hpp"

#include "hmadem/io/scenario_reader.hpp"
#include "hmadem/protocol/settle_stage.hpp"
#include "hmadem/protocol/sgc_definition.hpp"
#include "hmadem/specimen/scenario_setup.hpp"

namespace hmadem::protocol {

SgcCounts checkSgcScenario(const std::string& scenarioFile,
                           const std::vector<std::string>& overrides) {
  io::ScenarioReader reader = io::ScenarioReader::fromFile(scenarioFile, overrides);
  // The same reads, in the same order, as runScenario and runSgc before their work starts.
  reader.choice("scenario.protocol", {"sgc"});
  reader.text("scenario.title", "");
  const specimen::SceneDefinition scene = specimen::readSceneDefinition(reader);
  readSettle(reader);
  const SgcDefinition sgc = readSgc(reader, scene);
  reader.finish();
  return {sgc.gyrations, sgc.nIni, sgc.nDes, sgc.nMax};
}

}  // namespace hmadem::protocol
