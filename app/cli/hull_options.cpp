#include "app/cli/hull_options.hpp"

#include <cmath>
#include <deque>
#include <fmt/format.h>
#include <iostream>
#include <sstream>

#include "solver/common/error.hpp"
#include "solver/geometry/default_hull.hpp"

namespace ssfsrvm::app {

namespace {

// Tables live as long as the program (commands are registered once, at start-up).
cases::ParamTable& newTable() {
  static std::deque<cases::ParamTable> tables;
  return tables.emplace_back();
}

// Every parameter of `table` that has a flag becomes a CLI option that sets it through the table,
// so that flags are checked (type, range, choices) exactly like case files.
void addFlags(CLI::App& cmd, cases::ParamTable& table) {
  for (const auto& p : table.params()) {
    if (p.flag.empty()) continue;
    std::string help = p.help + (p.unit.empty() ? "" : " [" + p.unit + "]");
    if (!p.choices.empty()) {
      std::string c;
      for (const auto& x : p.choices) c += (c.empty() ? "" : ", ") + x;
      help += " (" + c + ")";
    }
    const std::string key = p.key, flag = p.flag;
    if (std::holds_alternative<bool*>(p.target)) {
      cmd.add_flag_callback(flag, [&table, key, flag] { table.setFromText(key, "true", flag); }, help);
    } else {
      auto* opt = cmd.add_option_function<std::string>(
          flag, [&table, key, flag](const std::string& v) { table.setFromText(key, v, flag); }, help);
      opt->type_name(std::holds_alternative<std::string*>(p.target)       ? "TEXT"
                     : std::holds_alternative<std::vector<double>*>(p.target) ? "X,Y,..."
                     : std::holds_alternative<int*>(p.target)                 ? "INT"
                                                                              : "NUMBER");
      const std::string current = p.valueText();
      if (!current.empty() && current != "[]") opt->default_str(current);
    }
  }
}

}  // namespace

void addHullOptions(CLI::App& cmd, HullOptions& o) {
  auto& table = newTable();
  cases::declareHullSource(table, o);
  addFlags(cmd, table);
  cmd.add_option("--bilge-keel", o.bilge_keels,
                 "Bilge keels on both sides: x_start,x_end,span,thickness[,girth_fraction] in m "
                 "(girth 0 keel .. 1 waterline; omitted: the turn of the bilge). Repeatable");
}

void addConditionOptions(CLI::App& cmd, ConditionOptions& o) {
  auto& table = newTable();
  cases::declareCondition(table, o);
  addFlags(cmd, table);
}

void addStationOptions(CLI::App& cmd, StationOptions& o) {
  auto& table = newTable();
  cases::declareStations(table, o);
  addFlags(cmd, table);
}

geometry::Spacing spacingOf(const StationOptions& o) {
  return o.spacing == "cosine" ? geometry::Spacing::Cosine : geometry::Spacing::Uniform;
}

void addImageSizeOptions(CLI::App& cmd, int& width, int& height) {
  cmd.add_option("--width", width, "Picture width (px)")->check(CLI::Range(64, 8192))->capture_default_str();
  cmd.add_option("--height", height, "Picture height (px)")->check(CLI::Range(64, 8192))->capture_default_str();
}

void addCaseFile(CLI::App& cmd, HullOptions& h, ConditionOptions& c, StationOptions* stations) {
  auto& table = newTable();
  cases::declareHullInput(table, h, c);
  // Every command reads the whole case schema; keys it has no use for are accepted and ignored.
  static std::deque<StationOptions> unused;
  cases::declareStations(table, stations ? *stations : unused.emplace_back());
  cmd.add_option_function<std::string>(
      "case", [&table](const std::string& file) { table.loadFile(file); },
      "Case file (TOML) with [hull], [condition], [fluid] (and [stations]) tables; flags override it");
}

void addSetOption(CLI::App& cmd, HullOptions& h, ConditionOptions& c, StationOptions* stations) {
  auto& table = newTable();
  cases::declareHullInput(table, h, c);
  // Every command reads the whole case schema; keys it has no use for are accepted and ignored.
  static std::deque<StationOptions> unused;
  cases::declareStations(table, stations ? *stations : unused.emplace_back());
  cmd.add_option_function<std::vector<std::string>>(
      "--set",
      [&table](const std::vector<std::string>& items) {
        for (const auto& s : items) table.assign(s);
      },
      "Override any parameter: --set key=value (e.g. condition.kg=0.15). Repeatable");
}

namespace {

geometry::BilgeKeelSpec parseKeel(const std::string& text, double design_draft) {
  std::vector<double> v;
  std::stringstream ss(text);
  std::string item;
  while (std::getline(ss, item, ',')) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(item, &used));
      if (used != item.size()) throw std::invalid_argument(item);
    } catch (const std::exception&) {
      throw InputError("--bilge-keel", fmt::format("'{}' is not a number in '{}'", item, text));
    }
  }
  if (v.size() != 4 && v.size() != 5)
    throw InputError("--bilge-keel",
                     fmt::format("'{}' needs x_start,x_end,span,thickness[,girth_fraction]", text));
  geometry::BilgeKeelSpec k;
  k.x_start = v[0];
  k.x_end = v[1];
  k.span = v[2];
  k.thickness = v[3];
  if (v.size() == 5) k.girth_fraction = v[4];
  k.design_draft = design_draft;
  return k;
}

}  // namespace

ResolvedHull resolveHull(const HullOptions& h, const ConditionOptions& c) {
  ResolvedHull r;
  double design_draft = 0;
  if (h.hull.empty()) {
    geometry::DefaultHull def = geometry::makeDefaultHull();
    r.is_default = true;
    design_draft = def.design_draft;
    r.loaded = geometry::importMesh(std::move(def.mesh), {});
    r.loaded.mesh.name = "default frigate-like hull";
    if (!h.no_bilge_keels) r.keels = def.keels;
    r.condition.draft = def.design_draft;
    r.condition.kg = def.kg;
  } else {
    geometry::ImportOptions io;
    io.scale = geometry::unitScale(h.unit) * h.scale;
    io.forward = h.forward;
    io.up = h.up;
    if (!h.offset.empty() && h.offset.size() != 3)
      throw InputError("hull.offset", fmt::format("needs three values x,y,z, got {}", h.offset.size()));
    if (h.offset.size() == 3) io.offset = geometry::Vec3(h.offset[0], h.offset[1], h.offset[2]);
    io.mirror = h.mirror == "yes" ? geometry::Mirror::Always
                : h.mirror == "no" ? geometry::Mirror::Never
                                   : geometry::Mirror::Auto;
    r.loaded = geometry::loadHull(h.hull, io);
  }
  for (const auto& w : r.loaded.report.warnings) std::cerr << "warning: " << w << "\n";

  if (c.draft && c.mass) throw InputError("--draft/--mass", "give the draft or the mass, not both");
  if (c.draft) { r.condition.draft = c.draft; }
  if (c.mass) { r.condition.mass = c.mass; r.condition.draft.reset(); }
  if (c.kg) r.condition.kg = c.kg;
  r.condition.lcg = c.lcg;
  r.condition.tcg = c.tcg;
  r.condition.heel = c.heel_deg * M_PI / 180.0;
  r.condition.trim = c.trim_deg * M_PI / 180.0;
  r.condition.x_ref = c.x_ref;
  r.condition.rho = c.rho;
  if (r.condition.draft) design_draft = *r.condition.draft;
  for (const auto& k : h.bilge_keels) {
    if (design_draft <= 0)
      throw InputError("--bilge-keel", "the keels' girth is measured to the waterline: give --draft as well");
    r.keels.push_back(parseKeel(k, design_draft));
  }
  return r;
}

std::vector<double> parseAngles(const std::string& spec, const std::string& option) {
  std::vector<double> out;
  auto num = [&](const std::string& s) {
    try {
      std::size_t used = 0;
      const double v = std::stod(s, &used);
      if (used != s.size()) throw std::invalid_argument(s);
      return v;
    } catch (const std::exception&) {
      throw InputError(option, fmt::format("'{}' is not a number (use a:step:b or a,b,c in degrees)", s));
    }
  };
  if (spec.find(':') != std::string::npos) {
    std::stringstream ss(spec);
    std::string a, st, b;
    std::getline(ss, a, ':');
    std::getline(ss, st, ':');
    std::getline(ss, b, ':');
    const double lo = num(a), step = num(st), hi = num(b);
    if (!(step > 0) || hi < lo) throw InputError(option, fmt::format("'{}' is not a range a:step:b", spec));
    for (int k = 0; lo + k * step <= hi + 1e-9 * step; ++k) out.push_back((lo + k * step) * M_PI / 180.0);
  } else {
    std::stringstream ss(spec);
    std::string item;
    while (std::getline(ss, item, ',')) out.push_back(num(item) * M_PI / 180.0);
  }
  for (double h : out)
    if (std::abs(h) >= M_PI / 2) throw InputError(option, "angles must lie within (-90, 90) degrees");
  return out;
}

}  // namespace ssfsrvm::app
