#pragma once
// Reads a CSV file with a header row into named numeric columns. Errors name the file, the line
// and the column (exit code 2 through InputError).

#include <optional>
#include <string>
#include <vector>

namespace hmadem::io {

class CsvTable {
 public:
  // Reads `path`. Blank lines and lines starting with '#' are skipped. Every row must have as many
  // fields as the header; every field must be a number.
  static CsvTable read(const std::string& path);

  const std::string& path() const { return path_; }
  std::size_t rows() const { return rows_; }
  bool has(const std::string& column) const;
  // The column's values; throws InputError naming the file and the missing column.
  const std::vector<double>& column(const std::string& name) const;
  // 1-based file line of data row `row`, for error messages.
  int lineOf(std::size_t row) const { return lines_.at(row); }
  const std::vector<std::string>& header() const { return header_; }

 private:
  std::string path_;
  std::vector<std::string> header_;
  std::vector<std::vector<double>> columns_;
  std::vector<int> lines_;
  std::size_t rows_ = 0;
};

// A CSV file read as text cells, for tables that mix words and numbers (study.csv): the header
// and every row, double quotes around a field removed. Throws InputError when the file cannot
// be opened or a row's field count differs from the header's.
struct CsvTextTable {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  // Index of a column in the header; nullopt when absent.
  std::optional<std::size_t> find(const std::string& column) const;
};
CsvTextTable readCsvText(const std::string& path);

}  // namespace hmadem::io
