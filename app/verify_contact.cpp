// `hmadem verify-contact --test relaxation|creep|sinusoid --Km N_PER_M --Cm NS_PER_M --Kk N_PER_M
// --Ck NS_PER_M [--overlap M] [--force N] [--amplitude N --frequency HZ [--preload N]]
// [--duration S] [--dt S] -o DIR`: two real particles through the engine's own step with the
// Burgers contact law, against the closed forms of chapters 2 and 3 (fig. 2.7/2.8 of the founding
// document). Writes DIR/verify.csv (time_s, simulated, analytic) and DIR/summary.json.

#include <fmt/core.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <string>

#include "commands.hpp"
#include "hmadem/core/error.hpp"
#include "hmadem/core/units.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/verification/contact_verification.hpp"

namespace hmadem::app {
namespace {

struct VerifyContactOptions {
  std::string test;
  verification::ContactVerificationRequest request;
  std::string outputDir;
  bool overwrite = false;
};

void writeCsv(const std::string& path, const verification::ContactVerificationResult& r) {
  std::ofstream out(path);
  if (!out) throw std::runtime_error("cannot write " + path);
  out << "time_s,simulated,analytic\n";
  for (const auto& s : r.samples)
    out << fmt::format("{:.9g},{:.12g},{:.12g}\n", s.time_s, s.simulated, s.analytic);
  if (!out) throw std::runtime_error("cannot write " + path);
}

ExitCode run(VerifyContactOptions& o) {
  static const std::map<std::string, verification::VerificationTest> tests = {
      {"relaxation", verification::VerificationTest::Relaxation},
      {"creep", verification::VerificationTest::Creep},
      {"sinusoid", verification::VerificationTest::Sinusoid}};
  o.request.test = tests.at(o.test);  // CLI11 has checked the name
  // Everything is checked before the run.
  const verification::ContactVerificationSettings s = verification::resolve(o.request);
  const std::filesystem::path dir(o.outputDir);
  for (const char* name : {"verify.csv", "summary.json"}) {
    if (std::filesystem::exists(dir / name) && !o.overwrite)
      throw InputError({(dir / name).string(), "-o", std::nullopt, "--overwrite to replace it"},
                       "output exists");
  }
  std::filesystem::create_directories(dir);

  const auto start = std::chrono::steady_clock::now();
  const verification::ContactVerificationResult r = verification::runContactVerification(s);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  writeCsv((dir / "verify.csv").string(), r);
  nlohmann::json j;
  j["protocol"] = "verify-contact";
  j["test"] = verification::testName(s.test);
  j["particles"] = 2;
  j["steps"] = r.steps;
  j["wall_seconds"] = seconds;
  j["max_relative_error"] = r.maxRelativeError;
  j["simulated"] = s.test == verification::VerificationTest::Relaxation ? "force_N" : "overlap_m";
  j["Km_N_per_m"] = s.contact.maxwellStiffness;
  j["Cm_N_s_per_m"] = s.contact.maxwellViscosity;
  j["Kk_N_per_m"] = s.contact.kelvinStiffness;
  j["Ck_N_s_per_m"] = s.contact.kelvinViscosity;
  j["dt_s"] = s.dt_s;
  j["duration_s"] = s.duration_s;
  j["stability_limit_s"] = s.stabilityLimit_s;
  j["particle_radius_m"] = s.radius_m;
  j["particle_mass_kg"] = s.mass_kg;
  if (s.filmThickness_m > 0.0) {
    j["film_thickness_um"] = s.filmThickness_m / units::um;
    j["film_residual_um"] = s.filmResidual_m / units::um;
    j["squeezable_film_m"] = s.allowance_m();
    j["core_stiffness_N_per_m"] = s.coreStiffness_N_per_m;
    j["simulated"] =
        s.test == verification::VerificationTest::Relaxation ? "force_N" : "film_compression_m";
    j["analytic_kind"] = s.analyticIsBound ? "bound" : "closed_form";
  }
  switch (s.test) {
    case verification::VerificationTest::Relaxation:
      j["overlap_m"] = s.overlap_m;
      break;
    case verification::VerificationTest::Creep:
      j["force_N"] = s.force_N;
      break;
    case verification::VerificationTest::Sinusoid:
      j["amplitude_N"] = s.amplitude_N;
      j["frequency_Hz"] = s.frequency_Hz;
      j["preload_N"] = s.preload_N;
      j["steady_state_from_s"] = s.steadyStart_s;
      j["stiffness_modulus_simulated"] = r.stiffnessSimulated_N_per_m;
      j["stiffness_modulus_analytic"] = r.stiffnessAnalytic_N_per_m;
      j["phase_deg_simulated"] = r.phaseSimulated_deg;
      j["phase_deg_analytic"] = r.phaseAnalytic_deg;
      break;
  }
  io::writeJsonFile((dir / "summary.json").string(), j);

  fmt::print("verify-contact {}: {} steps of {:.3g} s, max relative error {:.3e}\n",
             verification::testName(s.test), r.steps, s.dt_s, r.maxRelativeError);
  if (s.test == verification::VerificationTest::Sinusoid) {
    fmt::print("  |E*| {:.6g} N/m (analytic {:.6g}), phase {:.4f}° (analytic {:.4f}°)\n",
               r.stiffnessSimulated_N_per_m, r.stiffnessAnalytic_N_per_m, r.phaseSimulated_deg,
               r.phaseAnalytic_deg);
  }
  fmt::print("wrote {}/verify.csv, summary.json\n", o.outputDir);
  return 0;
}

// CLI11 option bound to a std::optional<double>.
void addOptional(CLI::App* cmd, const std::string& name, std::optional<double>& target,
                 const std::string& help) {
  cmd->add_option_function<double>(
      name, [&target](const double& v) { target = v; }, help);
}

}  // namespace

void addVerifyContactCommand(CLI::App& root, CommandRunner& runner) {
  auto o = std::make_shared<VerifyContactOptions>();
  CLI::App* cmd = root.add_subcommand(
      "verify-contact",
      "Verify the Burgers contact law with two particles run through the engine's own step: "
      "relaxation at a fixed overlap (eq. 2.41), creep under a fixed force (eq. 3.5) or a "
      "sinusoidal force about a preload (|E*| and phase, eq. 3.10-3.16). Parameters in contact "
      "form. Writes DIR/verify.csv (time_s, simulated, analytic) and DIR/summary.json.");
  cmd->add_option("--test", o->test, "relaxation, creep or sinusoid")
      ->required()
      ->check(CLI::IsMember({"relaxation", "creep", "sinusoid"}));
  auto& c = o->request.contact;
  cmd->add_option("--Km", c.maxwellStiffness, "Maxwell spring K_m, N/m")->required();
  cmd->add_option("--Cm", c.maxwellViscosity, "Maxwell dashpot C_m, N·s/m")->required();
  cmd->add_option("--Kk", c.kelvinStiffness, "Kelvin spring K_k, N/m")->required();
  cmd->add_option("--Ck", c.kelvinViscosity, "Kelvin dashpot C_k, N·s/m")->required();
  auto& r = o->request;
  addOptional(cmd, "--overlap", r.overlap_m, "relaxation: fixed overlap, m (default 1e-3 R)");
  // --force is the creep force (checks rely on the name); a user who types it to overwrite gets
  // told what it is and where overwriting is (issue 15), not "1 required FLOAT missing".
  cmd->add_option_function<std::string>(
         "--force",
         [&r](const std::string& text) {
           double value = 0.0;
           if (text.empty() || !CLI::detail::lexical_cast(text, value)) {
             throw CLI::ValidationError(
                 "--force", "is the creep force in newtons (e.g. --force 0.01), not '" + text +
                                "'; to replace an existing verify.csv / summary.json, use "
                                "--overwrite");
           }
           r.force_N = value;
         },
         "creep: fixed force, N (default K_m·1e-3 R); to replace an existing output, use "
         "--overwrite")
      ->expected(0, 1)
      ->type_name("NEWTONS");
  addOptional(cmd, "--amplitude", r.amplitude_N, "sinusoid: force amplitude, N");
  addOptional(cmd, "--frequency", r.frequency_Hz, "sinusoid: frequency, Hz");
  addOptional(cmd, "--preload", r.preload_N, "sinusoid: static preload, N (default 2 × amplitude)");
  addOptional(cmd, "--duration", r.duration_s,
              "simulated time, s (default: 6 slow relaxation times; creep max(10 τ_k, τ_m); "
              "sinusoid transient + 2 periods)");
  addOptional(cmd, "--dt", r.dt_s,
              "time step, s (default: a quarter of the stability limit or "
              "1/400 of the fastest time of the test)");
  cmd->add_option("--radius", r.radius_m, "radius of both particles, m (fig. 2.7: R = 1)")
      ->capture_default_str();
  addOptional(cmd, "--mass", r.mass_kg,
              "mass of the free particle, kg (default: quasi-static, natural frequency 200× the "
              "fastest rate of the test)");
  cmd->add_option_function<double>(
      "--film-thickness-um", [&r](const double& v) { r.filmThickness_m = v * units::um; },
      "creep or relaxation with a mastic film of this thickness on each particle, µm "
      "(CoatedStoneLaw): the creep saturates at the squeezable film 2(t - t_r)");
  cmd->add_option_function<double>(
      "--film-residual-um", [&r](const double& v) { r.filmResidual_m = v * units::um; },
      "with --film-thickness-um: residual film t_r on each particle where the stones bear, µm "
      "(default 0)");
  addOptional(cmd, "--core-stiffness", r.coreStiffness_N_per_m,
              "with --film-thickness-um: stone-on-stone stiffness K_c, N/m (default 1000 K_m)");
  cmd->add_option("-o,--output", o->outputDir, "output folder")->required();
  cmd->add_flag("--overwrite", o->overwrite, "replace an existing verify.csv / summary.json");
  cmd->callback([o, &runner] { runner = [o] { return run(*o); }; });
}

}  // namespace hmadem::app
