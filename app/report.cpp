// `hmadem report DIR [-o FILE.html] [--lab LAB.csv] [--force]`: one self-contained HTML page of a
// run, study, voids or fit folder (issue 19): the compaction curve as SGC software draws it,
// traces, quasi-static monitors, air-void profiles, sections of the specimen and the settings.

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <optional>
#include <string>

#include "commands.hpp"
#include "hmadem/io/lab_curve.hpp"
#include "hmadem/report/folder_report.hpp"

namespace hmadem::app {
namespace {

struct ReportOptions {
  std::string dir;
  std::string output;
  std::string lab;
  bool force = false;
};

ExitCode runReport(const ReportOptions& o) {
  namespace fs = std::filesystem;
  const fs::path out = o.output.empty() ? fs::path(o.dir) / "report.html" : fs::path(o.output);
  std::optional<io::LabCurve> lab;
  if (!o.lab.empty()) lab = io::readLabCurve(o.lab);
  const std::string html = report::folderReportHtml(o.dir, lab);
  report::writeReport(out, html, o.force);
  fmt::print("wrote {}\n", out.string());
  return 0;
}

}  // namespace

void addReportCommand(CLI::App& root, CommandRunner& runner) {
  auto* cmd = root.add_subcommand(
      "report",
      "One self-contained HTML page (no network, no script) of a run, study, voids or fit folder");
  auto o = std::make_shared<ReportOptions>();
  cmd->add_option("DIR", o->dir, "folder written by hmadem run, study, voids or fit-burgers")
      ->required();
  cmd->add_option("-o,--output", o->output, "the page to write (default DIR/report.html)");
  cmd->add_option("--lab", o->lab,
                  "laboratory compaction curve to draw beside a run's (CSV: gyrations,gmm_pct)");
  cmd->add_flag("--force", o->force, "replace an existing file that is not an hmadem report");
  cmd->callback([&runner, o] { runner = [o]() -> ExitCode { return runReport(*o); }; });
}

}  // namespace hmadem::app
