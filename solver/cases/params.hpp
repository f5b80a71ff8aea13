#pragma once
// One declaration per parameter. A ParamTable binds dotted keys ("hull.draft") to fields of a
// case struct, with help, unit, range and choices; the case file (TOML), the command line
// (--set key=value and per-parameter flags) and the GUI's panel are all driven from it, so a
// parameter is declared once. Errors name the place: file and line, or the option.
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

namespace ssfsrvm::cases {

using ParamTarget = std::variant<bool*, int*, double*, std::string*, std::optional<double>*, std::vector<double>*>;

struct Param {
  std::string key;   // dotted path in the case file, e.g. "condition.kg"
  std::string help;
  std::string unit;  // SI unit, or "deg" where the user-facing value is in degrees
  ParamTarget target;
  std::optional<double> min, max;    // inclusive range for numbers (each element of a list)
  std::vector<std::string> choices;  // allowed strings
  std::string flag;                  // command-line flag, e.g. "--kg"; empty: only --set
  std::string origin;                // where the value came from: "default", "file:line", "--kg", "--set"

  Param& range(std::optional<double> lo, std::optional<double> hi) { min = lo; max = hi; return *this; }
  Param& oneOf(std::vector<std::string> c) { choices = std::move(c); return *this; }
  Param& cli(std::string f) { flag = std::move(f); return *this; }
  std::string typeName() const;
  std::string valueText() const;  // current value as TOML text
};

class ParamTable {
public:
  Param& add(std::string key, ParamTarget target, std::string help, std::string unit = "");

  // Reads a TOML case file. Unknown keys, wrong types and values out of range are InputErrors
  // naming "file:line" and the key.
  void loadFile(const std::filesystem::path& file);
  void loadText(std::string_view text, const std::string& source_name);
  // Applies "key=value" (the --set option); the value is parsed as its parameter's type.
  void assign(std::string_view assignment, const std::string& origin = "--set");
  // Sets one parameter from text (flags and --set); throws InputError naming `origin` and the key.
  void setFromText(const std::string& key, std::string_view text, const std::string& origin);

  const Param* find(std::string_view key) const;
  Param* find(std::string_view key);
  std::vector<Param>& params() { return params_; }
  const std::vector<Param>& params() const { return params_; }

  // The whole table as a documented TOML file (every key with its help, unit and range).
  std::string toToml() const;

private:
  std::vector<Param> params_;
};

}  // namespace ssfsrvm::cases
