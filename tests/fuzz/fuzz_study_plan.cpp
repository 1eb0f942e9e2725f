// Fuzz harness: a study plan (docs/formats/study.md), read and expanded into its specimens as
// `hmadem study` does before it starts any run; relative base scenarios resolve in the
// workspace's copy of examples/.

#include "fuzz_support.hpp"
#include "hmadem/study/study_plan.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace hmadem;
  const std::string path = fuzz::writeInput(data, size, "plan.toml");
  fuzz::expectCleanOutcome(path, [&] {
    const study::StudyPlan plan = study::readStudyPlan(path);
    study::baseScenarios(plan);
    study::expandSpecimens(plan);
  });
  return 0;
}
