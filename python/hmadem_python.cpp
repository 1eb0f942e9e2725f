// hmadem._core: the C++ library seen from Python (issue 19). Only thin calls live here: the
// Python package (hmadem/__init__.py) builds the user's objects from them. Every file is read by
// the same C++ reader the command line uses, so Python and the commands see the same numbers;
// an InputError becomes hmadem.InputError (a ValueError) with the file, key, line and expected
// range as attributes.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <charconv>
#include <limits>
#include <string>
#include <vector>

#include "hmadem/core/error.hpp"
#include "hmadem/core/version.hpp"
#include "hmadem/io/burgers_fit_run.hpp"
#include "hmadem/io/csv_reader.hpp"
#include "hmadem/io/lab_curve.hpp"
#include "hmadem/io/mix_report.hpp"
#include "hmadem/io/run_folder.hpp"
#include "hmadem/io/summary_json.hpp"
#include "hmadem/io/voids_report.hpp"
#include "hmadem/mix/mix_file.hpp"
#include "hmadem/protocol/run_scenario.hpp"
#include "hmadem/report/folder_report.hpp"
#include "hmadem/rheology/burgers_model.hpp"

namespace py = pybind11;

void bindFormulas(py::module_& m);  // bind_formulas.cpp

namespace {

// Columns of a numeric CSV file, in header order, as numpy arrays.
py::dict readCsvColumns(const std::string& path) {
  const hmadem::io::CsvTable table = hmadem::io::CsvTable::read(path);
  py::dict columns;
  for (const std::string& name : table.header()) {
    const std::vector<double>& values = table.column(name);
    columns[py::str(name)] =
        py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
  }
  return columns;
}

// A CSV file with text cells (study.csv: specimen names, level labels) as a list of dicts of
// strings, read by the reader of `hmadem report`'s study page.
py::list readCsvRows(const std::string& path) {
  const hmadem::io::CsvTextTable table = hmadem::io::readCsvText(path);
  py::list rows;
  for (const auto& cells : table.rows) {
    py::dict row;
    for (std::size_t k = 0; k < table.header.size(); ++k) {
      row[py::str(table.header[k])] = k < cells.size() ? cells[k] : std::string();
    }
    rows.append(row);
  }
  return rows;
}

// A CSV file of words and numbers (design.csv, calibration.csv: run names beside numbers) as
// columns in header order: a column whose every cell is a number or empty (an unknown value) is a
// numpy array, NaN where empty, parsed as CsvTable parses numbers (std::from_chars); any other
// column is a list of its strings.
py::dict readCsvTable(const std::string& path) {
  const hmadem::io::CsvTextTable table = hmadem::io::readCsvText(path);
  py::dict columns;
  for (std::size_t k = 0; k < table.header.size(); ++k) {
    std::vector<double> values;
    std::vector<std::string> cells;
    bool numeric = true;
    for (const auto& row : table.rows) {
      const std::string cell = k < row.size() ? row[k] : std::string();
      cells.push_back(cell);
      double value = std::numeric_limits<double>::quiet_NaN();
      if (!cell.empty()) {
        const auto [ptr, ec] = std::from_chars(cell.data(), cell.data() + cell.size(), value);
        numeric = numeric && ec == std::errc() && ptr == cell.data() + cell.size();
      }
      values.push_back(value);
    }
    if (numeric) {
      columns[py::str(table.header[k])] =
          py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
    } else {
      columns[py::str(table.header[k])] = py::cast(cells);
    }
  }
  return columns;
}

std::string readJsonText(const std::string& path) {
  return hmadem::io::readJsonFile(path).dump();
}

int runScenario(const std::string& scenario, const std::string& out,
                const std::vector<std::string>& overrides, int threads, bool force, bool strict) {
  hmadem::protocol::RunOptions options;
  options.scenarioFile = scenario;
  options.outputDir = out;
  options.overrides = overrides;
  options.threads = threads;
  options.force = force;
  options.strict = strict;
  // A run takes minutes: let other Python threads go on meanwhile.
  py::gil_scoped_release release;
  return hmadem::protocol::runScenario(options);
}

py::list snapshotIndex(const std::string& path) {
  py::list rows;
  for (const auto& e : hmadem::io::readSnapshotIndex(path)) {
    py::dict row;
    row["index"] = e.index;
    row["cycle"] = e.cycle;
    row["height_mm"] = e.height_mm;
    row["specimen"] = e.specimen;
    rows.append(row);
  }
  return rows;
}

void writeFolderReport(const std::string& dir, const std::string& out, const std::string& lab,
                       bool force) {
  std::optional<hmadem::io::LabCurve> curve;
  if (!lab.empty()) curve = hmadem::io::readLabCurve(lab);
  hmadem::report::writeReport(out, hmadem::report::folderReportHtml(dir, curve), force);
}

// `hmadem mix FILE --json`'s object, as JSON text.
std::string mixReportText(const std::string& path) {
  return hmadem::io::mixReport(hmadem::mix::readMixFile(path), path).dump();
}

// `hmadem voids RUN_DIR [--snapshot K] --layers L --regions R [--force]`: writes voids.json, .csv,
// .svg where the command does and returns voids.json's path.
std::string writeRunVoids(const std::string& runDir, int snapshot, int layers, int regions,
                          bool force) {
  hmadem::analysis::AirVoidParameters parameters;
  parameters.layers = layers;
  parameters.regions = regions;
  const auto result =
      hmadem::io::writeVoidsReport(hmadem::io::voidsInputOf(runDir, snapshot), parameters, force);
  return result.files.at(0);
}

// `hmadem fit-burgers`: writes fit.json, burgers.toml, fit.svg (and solver.log) into `out` and
// returns (fit.json's path, the warnings in words).
py::tuple fitBurgers(const std::string& data, double temperature_C, const std::string& out,
                     double referenceTemperature_C, const std::string& shift,
                     const std::vector<double>& window_Hz, int pointsPerDecade, bool force) {
  hmadem::io::BurgersFitRequest request;
  request.data = data;
  request.temperature_C = temperature_C;
  request.referenceTemperature_C = referenceTemperature_C;
  request.shift = shift;
  request.window_Hz = window_Hz;
  request.pointsPerDecade = pointsPerDecade;
  request.outputDir = out;
  request.force = force;
  request.commandLine =
      "hmadem.fit_burgers(" + data + ", temperature_C=" + std::to_string(temperature_C) + ")";
  const hmadem::io::BurgersFitOutcome outcome = hmadem::io::fitBurgersToFolder(request);
  return py::make_tuple(outcome.files.at(0), outcome.warnings);
}

// |E*| and the phase angle (degrees) of a Burgers element at `frequency_Hz` (eq. 3.16, 3.13), in
// the units of E1 and E2 (MPa for a material, N/m for a contact).
py::tuple burgersDynamicModulus(double E1, double eta1, double E2, double eta2,
                                double frequency_Hz) {
  const hmadem::rheology::BurgersParameters p{E1, eta1, E2, eta2};
  const double omega = 2.0 * 3.14159265358979323846 * frequency_Hz;
  return py::make_tuple(hmadem::rheology::dynamicModulus(p, omega),
                        hmadem::rheology::phaseAngle(p, omega) * 180.0 / 3.14159265358979323846);
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "hmadem's C++ library (use the hmadem package, not this module)";
  m.attr("version") = hmadem::kVersion;
  m.attr("commit") = hmadem::kCommit;
  static py::exception<hmadem::InputError> inputError(m, "InputError", PyExc_ValueError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const hmadem::InputError& e) {
      // An instance of hmadem.InputError, so that the context can ride on it as attributes.
      py::object error = py::reinterpret_borrow<py::object>(inputError.ptr())(e.what());
      const auto& c = e.context();
      error.attr("file") = c.file;
      error.attr("key") = c.key;
      error.attr("line") = c.line ? py::object(py::int_(*c.line)) : py::object(py::none());
      error.attr("expected") = c.expected;
      PyErr_SetObject(inputError.ptr(), error.ptr());
    }
  });
  m.def("read_csv_columns", &readCsvColumns, py::arg("path"));
  m.def("read_csv_rows", &readCsvRows, py::arg("path"));
  m.def("read_csv_table", &readCsvTable, py::arg("path"));
  m.def("read_json_text", &readJsonText, py::arg("path"));
  m.def("read_snapshot_index", &snapshotIndex, py::arg("path"));
  m.def("run_scenario", &runScenario, py::arg("scenario"), py::arg("out"), py::arg("overrides"),
        py::arg("threads"), py::arg("force"), py::arg("strict"));
  m.def("mix_report_text", &mixReportText, py::arg("path"));
  m.def("write_run_voids", &writeRunVoids, py::arg("run_dir"), py::arg("snapshot"),
        py::arg("layers"), py::arg("regions"), py::arg("force"));
  m.def("fit_burgers", &fitBurgers, py::arg("data"), py::arg("temperature_C"), py::arg("out"),
        py::arg("reference_temperature_C"), py::arg("shift"), py::arg("window_Hz"),
        py::arg("points_per_decade"), py::arg("force"));
  m.def("burgers_dynamic_modulus", &burgersDynamicModulus, py::arg("E1"), py::arg("eta1"),
        py::arg("E2"), py::arg("eta2"), py::arg("frequency_Hz"));
  m.def("write_report", &writeFolderReport, py::arg("dir"), py::arg("out"), py::arg("lab"),
        py::arg("force"));
  bindFormulas(m);
}
