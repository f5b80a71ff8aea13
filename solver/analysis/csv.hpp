#pragma once
// Reading experiment and trace files: a header row of column names, then one row per line.
// Cells are separated by commas, semicolons or white space (the separator is taken from the
// header line: a comma if it has one, else a semicolon, else white space). Blank lines and
// lines starting with '#' are skipped. Cells are kept as text and converted on request, so a
// file may hold text columns (a section name) beside numeric ones.
// Every problem is an InputError whose `where` is "file:line" (or the file).
#include <cstddef>
#include <filesystem>
#include <string>
#include <vector>

namespace ssfsrvm::analysis {

class Table {
public:
  Table() = default;
  Table(std::string source, std::vector<std::string> names);

  const std::string& source() const { return source_; }
  const std::vector<std::string>& names() const { return names_; }
  std::size_t rows() const { return cells_.size(); }
  bool has(const std::string& name) const;
  // Throws InputError naming the file and the columns it has.
  std::size_t index(const std::string& name) const;

  // Numeric column. A cell that is empty, not a number or (unless allow_nonfinite) not finite is
  // an InputError "file:line: column 'name': ...".
  std::vector<double> numbers(const std::string& name, bool allow_nonfinite = false) const;
  const std::string& text(std::size_t row, const std::string& name) const;
  std::size_t line(std::size_t row) const { return lines_[row]; }  // 1-based line in the file

  void addRow(std::vector<std::string> cells, std::size_t line);

private:
  std::string source_;
  std::vector<std::string> names_;
  std::vector<std::vector<std::string>> cells_;
  std::vector<std::size_t> lines_;
};

// Parses text (for tests and in-memory data); `source` names it in messages.
Table parseTable(const std::string& text, const std::string& source);
// Reads a file (gzip-compressed files are not expected here).
Table readTable(const std::filesystem::path& file);

}  // namespace ssfsrvm::analysis
