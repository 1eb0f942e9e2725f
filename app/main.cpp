// hmadem: discrete element compaction of hot-mix asphalt. Dispatches to one subcommand per file.

#include <fmt/core.h>

#include <csignal>
#include <exception>

#include "commands.hpp"
#include "hmadem/core/error.hpp"
#include "hmadem/core/output_error.hpp"
#include "hmadem/core/version.hpp"

int main(int argc, char** argv) {
  CLI::App root{
      "hmadem: discrete element compaction of hot-mix asphalt (Superpave gyratory, vibratory and "
      "linear kneading compactors), mix volumetrics, mastic rheology and air-void analysis."};
  root.require_subcommand(1);
  root.set_version_flag("--version",
                        fmt::format("hmadem {} (commit {})", hmadem::kVersion, hmadem::kCommit));
  hmadem::app::CommandRunner runner;
  // One line per subcommand file (see commands.hpp).
  hmadem::app::addRunCommand(root, runner);
  hmadem::app::addMixCommand(root, runner);
  hmadem::app::addFitBurgersCommand(root, runner);
  hmadem::app::addVoidsCommand(root, runner);
  hmadem::app::addVerifyContactCommand(root, runner);
  hmadem::app::addStudyCommand(root, runner);
  hmadem::app::addReportCommand(root, runner);
  hmadem::app::addDesignCommand(root, runner);
  hmadem::app::addCalibrateCommand(root, runner);

  try {
    root.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = root.exit(e);
    return code == 0 ? 0 : 2;  // a command-line mistake is bad input
  }
  // Past a file size limit (ulimit -f) a write fails with EFBIG and the program says so, instead
  // of dying of SIGXFSZ without a word.
  std::signal(SIGXFSZ, SIG_IGN);
  try {
    return runner ? runner() : 0;
  } catch (const hmadem::InputError& e) {
    fmt::print(stderr, "hmadem: error: {}\n", e.what());
    return 2;
  } catch (const hmadem::OutputError& e) {
    fmt::print(stderr, "hmadem: error: {}{}\n", e.what(),
               e.filesKept() ? "; the files written before are kept whole (a run goes on from "
                               "its last checkpoint with --resume once there is room)"
                             : "");
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "hmadem: internal failure: {}\n", e.what());
    return 1;
  }
}
