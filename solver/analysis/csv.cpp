#include "solver/analysis/csv.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fmt/format.h>
#include <fstream>
#include <sstream>

#include "solver/common/error.hpp"

namespace ssfsrvm::analysis {

namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  std::string out = s.substr(a, b - a);
  if (out.size() >= 2 && out.front() == '"' && out.back() == '"') out = out.substr(1, out.size() - 2);
  return out;
}

enum class Sep { Comma, Semicolon, Space };

std::vector<std::string> split(const std::string& line, Sep sep) {
  std::vector<std::string> out;
  if (sep == Sep::Space) {
    std::istringstream ss(line);
    std::string item;
    while (ss >> item) out.push_back(trim(item));
    return out;
  }
  const char c = sep == Sep::Comma ? ',' : ';';
  std::string cur;
  bool quoted = false;
  for (char ch : line) {
    if (ch == '"') quoted = !quoted;
    if (ch == c && !quoted) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += ch;
    }
  }
  out.push_back(trim(cur));
  return out;
}

bool blank(const std::string& line) {
  for (char ch : line)
    if (!std::isspace(static_cast<unsigned char>(ch))) return ch == '#';
  return true;
}

}  // namespace

Table::Table(std::string source, std::vector<std::string> names) : source_(std::move(source)), names_(std::move(names)) {}

bool Table::has(const std::string& name) const {
  for (const auto& n : names_)
    if (n == name) return true;
  return false;
}

std::size_t Table::index(const std::string& name) const {
  for (std::size_t i = 0; i < names_.size(); ++i)
    if (names_[i] == name) return i;
  std::string list;
  for (const auto& n : names_) list += (list.empty() ? "" : ", ") + (n.empty() ? std::string("''") : n);
  throw InputError(source_, fmt::format("no column '{}' (the header has: {})", name, list));
}

std::vector<double> Table::numbers(const std::string& name, bool allow_nonfinite) const {
  const std::size_t c = index(name);
  std::vector<double> out;
  out.reserve(cells_.size());
  for (std::size_t r = 0; r < cells_.size(); ++r) {
    const std::string& cell = cells_[r][c];
    const std::string where = fmt::format("{}:{}", source_, lines_[r]);
    if (cell.empty()) throw InputError(where, fmt::format("column '{}': empty cell", name));
    char* end = nullptr;
    errno = 0;
    const double v = std::strtod(cell.c_str(), &end);
    if (end == cell.c_str() || *end != '\0')
      throw InputError(where, fmt::format("column '{}': '{}' is not a number", name, cell));
    if (!allow_nonfinite && !std::isfinite(v))
      throw InputError(where, fmt::format("column '{}': '{}' is not a finite number", name, cell));
    out.push_back(v);
  }
  return out;
}

const std::string& Table::text(std::size_t row, const std::string& name) const { return cells_.at(row)[index(name)]; }

void Table::addRow(std::vector<std::string> cells, std::size_t line) {
  cells_.push_back(std::move(cells));
  lines_.push_back(line);
}

Table parseTable(const std::string& text, const std::string& source) {
  std::istringstream in(text);
  std::string line;
  std::size_t number = 0;
  Table table;
  Sep sep = Sep::Comma;
  bool have_header = false;
  while (std::getline(in, line)) {
    ++number;
    if (!line.empty() && line.back() == '\r') line.pop_back();
    if (blank(line)) continue;
    if (!have_header) {
      sep = line.find(',') != std::string::npos   ? Sep::Comma
            : line.find(';') != std::string::npos ? Sep::Semicolon
                                                  : Sep::Space;
      table = Table(source, split(line, sep));
      have_header = true;
      continue;
    }
    std::vector<std::string> cells = split(line, sep);
    if (cells.size() != table.names().size())
      throw InputError(fmt::format("{}:{}", source, number),
                       fmt::format("{} cells, the header has {}", cells.size(), table.names().size()));
    table.addRow(std::move(cells), number);
  }
  if (!have_header) throw InputError(source, "empty file (no header row)");
  return table;
}

Table readTable(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError(file.string(), "cannot open the file");
  std::ostringstream ss;
  ss << in.rdbuf();
  return parseTable(ss.str(), file.string());
}

}  // namespace ssfsrvm::analysis
