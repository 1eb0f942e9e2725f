// CSV input errors a laboratory file runs into (issue 15): a renamed column lists the columns
// found and suggests the near one; a semicolon-separated file is named as such.

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "hmadem/core/error.hpp"
#include "hmadem/io/csv_reader.hpp"

namespace hmadem::io {
namespace {

std::string writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("hmadem_csv_" + name);
  std::ofstream(path) << text;
  return path.string();
}

TEST(CsvReader, RenamedColumnListsTheColumnsFound) {
  const std::string path = writeFile(
      "renamed.csv", "temperature_C,frequency_Hz,modulus_MPa\n4.4,10,8000\n21.1,10,3000\n");
  const CsvTable table = CsvTable::read(path);
  EXPECT_EQ(table.rows(), 2u);
  try {
    table.column("dynamic_modulus_MPa");
    ADD_FAILURE() << "a missing column was found";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.context().key, "dynamic_modulus_MPa");
    EXPECT_NE(what.find("'temperature_C', 'frequency_Hz', 'modulus_MPa'"), std::string::npos)
        << what;
    EXPECT_NE(what.find("did you mean 'modulus_MPa'?"), std::string::npos) << what;
  }
  // A column with nothing close: the list, no suggestion.
  try {
    table.column("phase_angle_deg");
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()).find("did you mean"), std::string::npos) << e.what();
  }
}

TEST(CsvReader, SemicolonSeparatedFileIsNamed) {
  const std::string path =
      writeFile("semicolon.csv", "# from a spreadsheet\ntemperature_C;frequency_Hz\n4,4;10\n");
  try {
    CsvTable::read(path);
    ADD_FAILURE() << "a semicolon file was read";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.context().line, 2);
    EXPECT_NE(what.find("separated by ';' (semicolon)"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace hmadem::io
