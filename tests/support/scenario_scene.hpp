#pragma once
// The scene of a scenario given as TOML text, as `hmadem run` builds it before its first stage:
// the tests that start from a scenario read it, check every key was used, and build.

#include <string>

#include "hmadem/engine/scene.hpp"
#include "hmadem/io/scenario_reader.hpp"
#include "hmadem/specimen/scenario_setup.hpp"

namespace hmadem::testing {

// `name` is the file name the reader's messages give.
inline Scene sceneFromScenario(const std::string& text, const std::string& name) {
  io::ScenarioReader reader = io::ScenarioReader::fromString(text, name);
  const specimen::SceneDefinition definition = specimen::readSceneDefinition(reader);
  reader.finish();
  return specimen::buildScene(definition);
}

}  // namespace hmadem::testing
