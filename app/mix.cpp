// `hmadem mix FILE.toml [--json]`: the mix report (io/mix_report.hpp) — gradation and sieve bands
// with their masses, Bailey ratios, volumetrics (eq. 4-1 of the founding document), and the
// founding document's cut-off study (mix/cutoff_study.hpp).

#include <fmt/core.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "commands.hpp"
#include "hmadem/io/mix_report.hpp"
#include "hmadem/mix/mix_file.hpp"

namespace hmadem::app {

void addMixCommand(CLI::App& root, CommandRunner& runner) {
  auto* cmd = root.add_subcommand(
      "mix",
      "Report a mix design: sieve bands and masses, Bailey ratios, volumetrics (eq. 4-1) "
      "and particle counts at each cut-off");
  auto file = std::make_shared<std::string>();
  auto asJson = std::make_shared<bool>(false);
  cmd->add_option("FILE", *file, "mix file (TOML, docs/formats/mix.md)")->required();
  cmd->add_flag("--json", *asJson, "print the report as JSON");
  cmd->callback([&runner, file, asJson] {
    runner = [file, asJson]() -> ExitCode {
      const nlohmann::json report = io::mixReport(mix::readMixFile(*file), *file);
      if (*asJson)
        fmt::print("{}\n", report.dump(2));
      else
        io::printMixReport(report);
      return 0;
    };
  });
}

}  // namespace hmadem::app
