#include "solver/cases/params.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fmt/format.h>
#include <fstream>
#include <functional>
#include <sstream>
#include <toml++/toml.h>

#include "solver/common/error.hpp"

namespace ssfsrvm::cases {

namespace {

template <class... F>
struct Overload : F... {
  using F::operator()...;
};
template <class... F>
Overload(F...) -> Overload<F...>;

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string_view::npos ? std::string() : std::string(s.substr(b, e - b + 1));
}

std::optional<double> parseNumber(std::string_view text) {
  const std::string t = trim(text);
  if (t.empty()) return std::nullopt;
  double v = 0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), v);
  if (res.ec != std::errc() || res.ptr != t.data() + t.size() || !std::isfinite(v)) return std::nullopt;
  return v;
}

std::string numberText(double v) { return fmt::format("{}", v); }

std::string tomlTypeName(const toml::node& n) {
  if (n.is_string()) return "a string";
  if (n.is_integer()) return "an integer";
  if (n.is_floating_point()) return "a number";
  if (n.is_boolean()) return "a boolean";
  if (n.is_array()) return "an array";
  if (n.is_table()) return "a table";
  return "a date or time";
}

// Nearest known key, for "did you mean" hints.
std::string nearest(const std::vector<Param>& params, std::string_view key) {
  auto distance = [](std::string_view a, std::string_view b) {
    std::vector<std::size_t> d(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) d[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
      std::size_t prev = d[0];
      d[0] = i;
      for (std::size_t j = 1; j <= b.size(); ++j) {
        const std::size_t cur = d[j];
        d[j] = std::min({d[j] + 1, d[j - 1] + 1, prev + (a[i - 1] == b[j - 1] ? 0 : 1)});
        prev = cur;
      }
    }
    return d[b.size()];
  };
  std::string best;
  std::size_t best_d = 4;  // only close matches are worth suggesting
  for (const auto& p : params) {
    const std::size_t dd = distance(p.key, key);
    if (dd < best_d) { best_d = dd; best = p.key; }
  }
  return best;
}

void checkRange(const Param& p, double v, const std::string& where) {
  if ((p.min && v < *p.min) || (p.max && v > *p.max))
    throw InputError(where, fmt::format("{} = {} is out of range [{}, {}]{}", p.key, v,
                                        p.min ? numberText(*p.min) : "-inf", p.max ? numberText(*p.max) : "inf",
                                        p.unit.empty() ? "" : " " + p.unit));
}

void checkChoice(const Param& p, const std::string& v, const std::string& where) {
  if (p.choices.empty() || std::find(p.choices.begin(), p.choices.end(), v) != p.choices.end()) return;
  std::string list;
  for (const auto& c : p.choices) list += (list.empty() ? "" : ", ") + c;
  throw InputError(where, fmt::format("{} = '{}' is not one of: {}", p.key, v, list));
}

}  // namespace

std::string Param::typeName() const {
  return std::visit(Overload{[](bool*) { return std::string("boolean"); }, [](int*) { return std::string("integer"); },
                             [](double*) { return std::string("number"); },
                             [](std::string*) { return std::string("string"); },
                             [](std::optional<double>*) { return std::string("number (optional)"); },
                             [](std::vector<double>*) { return std::string("list of numbers"); }},
                    target);
}

std::string Param::valueText() const {
  return std::visit(
      Overload{[](bool* b) { return std::string(*b ? "true" : "false"); }, [](int* i) { return std::to_string(*i); },
               [](double* d) { return numberText(*d); }, [](std::string* s) { return fmt::format("\"{}\"", *s); },
               [](std::optional<double>* o) { return *o ? numberText(**o) : std::string(); },
               [](std::vector<double>* v) {
                 std::string s = "[";
                 for (std::size_t i = 0; i < v->size(); ++i) s += (i ? ", " : "") + numberText((*v)[i]);
                 return s + "]";
               }},
      target);
}

Param& ParamTable::add(std::string key, ParamTarget target, std::string help, std::string unit) {
  if (find(key)) throw std::logic_error("parameter declared twice: " + key);
  Param p;
  p.key = std::move(key);
  p.target = target;
  p.help = std::move(help);
  p.unit = std::move(unit);
  p.origin = "default";
  params_.push_back(std::move(p));
  return params_.back();
}

const Param* ParamTable::find(std::string_view key) const {
  for (const auto& p : params_)
    if (p.key == key) return &p;
  return nullptr;
}

Param* ParamTable::find(std::string_view key) {
  for (auto& p : params_)
    if (p.key == key) return &p;
  return nullptr;
}

void ParamTable::setFromText(const std::string& key, std::string_view text, const std::string& origin) {
  Param* p = find(key);
  if (!p) {
    const std::string hint = nearest(params_, key);
    throw InputError(origin, fmt::format("unknown key '{}'{}", key, hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
  }
  const std::string t = trim(text);
  auto bad = [&](const std::string& what) {
    return InputError(origin, fmt::format("{}: expected {}, got '{}'", key, what, t));
  };
  std::visit(Overload{[&](bool* b) {
                        if (t == "true" || t == "1" || t == "yes") *b = true;
                        else if (t == "false" || t == "0" || t == "no") *b = false;
                        else throw bad("true or false");
                      },
                      [&](int* i) {
                        const auto v = parseNumber(t);
                        if (!v || *v != std::floor(*v) || std::abs(*v) > 2e9) throw bad("an integer");
                        checkRange(*p, *v, origin);
                        *i = static_cast<int>(*v);
                      },
                      [&](double* d) {
                        const auto v = parseNumber(t);
                        if (!v) throw bad("a number");
                        checkRange(*p, *v, origin);
                        *d = *v;
                      },
                      [&](std::string* s) {
                        std::string v = t;
                        if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
                        checkChoice(*p, v, origin);
                        *s = v;
                      },
                      [&](std::optional<double>* o) {
                        if (t.empty() || t == "none") { o->reset(); return; }
                        const auto v = parseNumber(t);
                        if (!v) throw bad("a number or none");
                        checkRange(*p, *v, origin);
                        *o = *v;
                      },
                      [&](std::vector<double>* l) {
                        std::string inner = t;
                        if (!inner.empty() && inner.front() == '[') inner = inner.substr(1);
                        if (!inner.empty() && inner.back() == ']') inner.pop_back();
                        std::vector<double> out;
                        std::stringstream ss(inner);
                        std::string item;
                        while (std::getline(ss, item, ',')) {
                          if (trim(item).empty()) continue;
                          const auto v = parseNumber(item);
                          if (!v) throw bad("a list of numbers");
                          checkRange(*p, *v, origin);
                          out.push_back(*v);
                        }
                        *l = std::move(out);
                      }},
             p->target);
  p->origin = origin;
}

void ParamTable::assign(std::string_view assignment, const std::string& origin) {
  const auto eq = assignment.find('=');
  if (eq == std::string_view::npos)
    throw InputError(origin, fmt::format("'{}' is not of the form key=value", assignment));
  setFromText(trim(assignment.substr(0, eq)), assignment.substr(eq + 1), origin);
}

void ParamTable::loadFile(const std::filesystem::path& file) {
  if (!std::filesystem::exists(file)) throw InputError(file.string(), "no such case file");
  std::ifstream in(file);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  loadText(text, file.string());
}

void ParamTable::loadText(std::string_view text, const std::string& source_name) {
  toml::table doc;
  try {
    doc = toml::parse(text, source_name);
  } catch (const toml::parse_error& e) {
    throw InputError(fmt::format("{}:{}", source_name, e.source().begin.line), std::string(e.description()));
  }
  // Walk every leaf; a table is a namespace, anything else a value for the key of its path.
  std::function<void(const toml::table&, const std::string&)> walk = [&](const toml::table& t, const std::string& prefix) {
    for (const auto& entry : t) {
      const toml::node& node = entry.second;  // not a structured binding: lambdas below capture it
      const std::string key =
          prefix.empty() ? std::string(entry.first.str()) : prefix + "." + std::string(entry.first.str());
      const std::string where = fmt::format("{}:{}", source_name, node.source().begin.line);
      if (const auto* sub = node.as_table()) {
        walk(*sub, key);
        continue;
      }
      Param* p = find(key);
      if (!p) {
        const std::string hint = nearest(params_, key);
        throw InputError(where, fmt::format("unknown key '{}'{}", key,
                                            hint.empty() ? "" : " (did you mean '" + hint + "'?)"));
      }
      auto wrong = [&](const char* what) {
        return InputError(where, fmt::format("{}: expected {}, got {}", key, what, tomlTypeName(node)));
      };
      std::visit(Overload{[&](bool* b) {
                            if (!node.is_boolean()) throw wrong("true or false");
                            *b = *node.value<bool>();
                          },
                          [&](int* i) {
                            if (!node.is_integer()) throw wrong("an integer");
                            const auto v = *node.value<std::int64_t>();
                            checkRange(*p, static_cast<double>(v), where);
                            *i = static_cast<int>(v);
                          },
                          [&](double* d) {
                            if (!node.is_number()) throw wrong("a number");
                            const double v = *node.value<double>();
                            checkRange(*p, v, where);
                            *d = v;
                          },
                          [&](std::string* s) {
                            if (!node.is_string()) throw wrong("a string");
                            const std::string v = *node.value<std::string>();
                            checkChoice(*p, v, where);
                            *s = v;
                          },
                          [&](std::optional<double>* o) {
                            if (!node.is_number()) throw wrong("a number");
                            const double v = *node.value<double>();
                            checkRange(*p, v, where);
                            *o = v;
                          },
                          [&](std::vector<double>* l) {
                            const auto* arr = node.as_array();
                            if (!arr) throw wrong("an array of numbers");
                            std::vector<double> out;
                            for (const auto& e : *arr) {
                              if (!e.is_number()) throw wrong("an array of numbers");
                              const double v = *e.value<double>();
                              checkRange(*p, v, where);
                              out.push_back(v);
                            }
                            *l = std::move(out);
                          }},
                 p->target);
      p->origin = where;
    }
  };
  walk(doc, "");
}

std::string ParamTable::toToml() const {
  // Group by the first component of the key, in declaration order.
  std::vector<std::string> sections;
  for (const auto& p : params_) {
    const auto dot = p.key.find('.');
    const std::string s = dot == std::string::npos ? "" : p.key.substr(0, dot);
    if (std::find(sections.begin(), sections.end(), s) == sections.end()) sections.push_back(s);
  }
  std::string out;
  for (const auto& s : sections) {
    if (!s.empty()) out += fmt::format("\n[{}]\n", s);
    for (const auto& p : params_) {
      const auto dot = p.key.find('.');
      if ((dot == std::string::npos ? "" : p.key.substr(0, dot)) != s) continue;
      std::string doc = p.help;
      if (!p.unit.empty()) doc += fmt::format(" [{}]", p.unit);
      if (p.min || p.max)
        doc += fmt::format(" range {}..{}", p.min ? numberText(*p.min) : "", p.max ? numberText(*p.max) : "");
      if (!p.choices.empty()) {
        std::string c;
        for (const auto& x : p.choices) c += (c.empty() ? "" : "|") + x;
        doc += " one of " + c;
      }
      out += fmt::format("# {} ({})\n", doc, p.typeName());
      const std::string name = dot == std::string::npos ? p.key : p.key.substr(dot + 1);
      const std::string value = p.valueText();
      out += value.empty() ? fmt::format("# {} =\n", name) : fmt::format("{} = {}\n", name, value);
    }
  }
  return out;
}

}  // namespace ssfsrvm::cases
