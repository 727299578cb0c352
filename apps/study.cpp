#include "apps/study.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

#include <fmt/format.h>

#include "apps/deck_reader.h"
#include "apps/input_error.h"
#include "numerics/number_text.h"

namespace vmbeam::app {

namespace fs = std::filesystem;

namespace {

// The most values one parameter may take (a range with a tiny step would otherwise fill memory).
constexpr long long kMaxValues = 100000;

std::string float_text(double v) {
  std::string s = numerics::number_text(v);
  // "5" would read back as a TOML integer; the deck accepts integers for numbers, but a float
  // stays a float so that it means what the study file wrote.
  if (std::isfinite(v) && s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

// A TOML basic string: quoted, with the quote, the backslash and control characters escaped.
std::string basic_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) {
      out += fmt::format("\\u{:04X}", static_cast<unsigned>(static_cast<unsigned char>(c)));
    } else {
      out += c;
    }
  }
  return out + "\"";
}

// Throws InputError for the first key of `table` (named under `prefix`) that is not `known`.
void reject_unknown_keys(const toml::table& table, const std::string& prefix, std::initializer_list<std::string_view> known) {
  for (const auto& [k, v] : table) {
    bool ok = false;
    for (const auto name : known) ok = ok || k.str() == name;
    if (!ok) throw InputError(prefix + std::string(k.str()), "", "unknown key");
  }
}

// A value as TOML text and as the study.csv label.
std::pair<std::string, std::string> value_text(const toml::node& n) {
  if (const auto* i = n.as_integer()) {
    const std::string s = std::to_string(i->get());
    return {s, s};
  }
  if (const auto* f = n.as_floating_point()) {
    const std::string s = float_text(f->get());
    return {s, s};
  }
  if (const auto* b = n.as_boolean()) {
    const std::string s = b->get() ? "true" : "false";
    return {s, s};
  }
  if (const auto* s = n.as_string()) return {basic_string(s->get()), s->get()};
  // Arrays and tables as inline TOML, element by element, so that they fit on one --set line.
  std::string text;
  if (const auto* a = n.as_array()) {
    text = "[";
    for (std::size_t i = 0; i < a->size(); ++i) text += (i ? ", " : "") + value_text(*a->get(i)).first;
    text += "]";
  } else if (const auto* t = n.as_table()) {
    text = "{";
    bool first = true;
    for (const auto& [k, v] : *t) {
      // Quoted: any key is valid so.
      text += std::string(first ? " " : ", ") + basic_string(std::string(k.str())) + " = " + value_text(v).first;
      first = false;
    }
    text += " }";
  }
  return {text, text};
}

bool valid_key(const std::string& key) {
  if (key.empty() || key.front() == '.' || key.back() == '.' || key.find("..") != std::string::npos) return false;
  for (const char c : key) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '-' || c == '.';
    if (!ok) return false;
  }
  return true;
}

// The values of a range: from, to and either count or step (spacing linear or log).
void read_range(DeckReader& r, const toml::table& p, const std::string& k, StudyParameter& out) {
  const std::string kfrom = k + ".from", kto = k + ".to", kcount = k + ".count", kstep = k + ".step",
                    kspacing = k + ".spacing";
  if (!r.has(kfrom) || !r.has(kto)) {
    const std::string missing = r.has(kfrom) ? kto : kfrom;
    throw InputError(missing, "", "a range needs from and to (or give values)");
  }
  const double from = *r.number(kfrom);
  const double to = *r.number(kto);
  const bool integers = p["from"].is_integer() && p["to"].is_integer() && (!p["step"] || p["step"].is_integer());
  const std::string spacing = r.string(kspacing).value_or("linear");
  if (spacing != "linear" && spacing != "log") {
    throw InputError(kspacing, "\"" + spacing + "\"", "must be \"linear\" or \"log\"");
  }
  const bool log = spacing == "log";
  if (r.has(kcount) == r.has(kstep)) {
    throw InputError(r.has(kcount) ? kstep : kcount, "", "a range needs exactly one of count and step");
  }
  long long count = 0;
  double step = 0.0;
  if (r.has(kcount)) {
    count = *r.integer(kcount);
    if (count < 1 || count > kMaxValues) {
      throw InputError(kcount, std::to_string(count), "must be a whole number from 1 to " + std::to_string(kMaxValues));
    }
    if (count == 1 && from != to) throw InputError(kcount, "1", "a range from " + format_value(from) + " to " + format_value(to) + " needs count >= 2");
  } else {
    if (log) throw InputError(kstep, r.value_text(kstep), "a log range takes count, not step");
    step = *r.number(kstep);
    if (step == 0.0 || (to - from) * step < 0.0) {
      throw InputError(kstep, format_value(step), "must be nonzero and lead from " + format_value(from) + " to " + format_value(to));
    }
    // Tolerant of the round-off in (to - from) / step, so that to is included when it is on the grid.
    const double n = std::floor((to - from) / step * (1.0 + 1e-12) + 1e-9);
    if (!(n < static_cast<double>(kMaxValues))) {
      throw InputError(kstep, format_value(step), "makes more than " + std::to_string(kMaxValues) + " values");
    }
    count = static_cast<long long>(n) + 1;
  }
  if (log && (!(from > 0.0) || !(to > 0.0))) {
    throw InputError(from > 0.0 ? kto : kfrom, format_value(from > 0.0 ? to : from), "a log range needs positive ends");
  }
  if (integers && log) throw InputError(kspacing, "\"log\"", "a log range needs floating-point ends (write from = 1.0)");
  for (long long i = 0; i < count; ++i) {
    std::string text;
    if (integers) {
      const long long a = static_cast<long long>(from), b = static_cast<long long>(to);
      long long v = 0;
      if (step != 0.0) {
        v = a + i * static_cast<long long>(step);
      } else if (count == 1) {
        v = a;
      } else {
        if ((b - a) % (count - 1) != 0) {
          throw InputError(kcount, std::to_string(count),
                           "integer ends " + std::to_string(a) + " and " + std::to_string(b) +
                               " are not divided evenly into " + std::to_string(count - 1) + " steps");
        }
        v = a + i * ((b - a) / (count - 1));
      }
      text = std::to_string(v);
    } else {
      double v = 0.0;
      if (step != 0.0) v = from + static_cast<double>(i) * step;
      else if (count == 1) v = from;
      else if (i == count - 1) v = to;  // the end exactly, not from + (to - from) with round-off
      else if (log) v = std::exp(std::log(from) + static_cast<double>(i) * (std::log(to) - std::log(from)) / static_cast<double>(count - 1));
      else v = from + (to - from) * static_cast<double>(i) / static_cast<double>(count - 1);
      text = float_text(v);
    }
    out.values.push_back(text);
    out.labels.push_back(text);
  }
}

}  // namespace

std::size_t Study::case_count() const {
  if (parameters.empty()) return 0;
  std::size_t n = combine == Combine::zip ? parameters.front().values.size() : 1;
  if (combine == Combine::grid) {
    for (const auto& p : parameters) n *= p.values.size();
  }
  return n;
}

StudyCase Study::make_case(std::size_t i) const {
  StudyCase c;
  c.index = i;
  c.value_index.resize(parameters.size());
  if (combine == Combine::zip) {
    for (auto& v : c.value_index) v = i;
  } else {
    std::size_t rest = i;
    for (std::size_t k = parameters.size(); k-- > 0;) {
      c.value_index[k] = rest % parameters[k].values.size();
      rest /= parameters[k].values.size();
    }
  }
  c.sets = fixed_sets;
  for (std::size_t k = 0; k < parameters.size(); ++k) {
    c.sets.push_back(parameters[k].key + "=" + parameters[k].values[c.value_index[k]]);
  }
  return c;
}

std::string Study::case_name(std::size_t i) const {
  const std::string digits = std::to_string(i);
  const std::size_t width = std::max<std::size_t>(4, std::to_string(case_count() > 0 ? case_count() - 1 : 0).size());
  return "case_" + std::string(width > digits.size() ? width - digits.size() : 0, '0') + digits;
}

Study parse_study(const toml::table& root, const std::string& folder, const std::string& path,
                  const std::vector<std::string>& extra_sets) {
  // The study's own key check, not DeckReader's: values may be tables whose keys are the deck's.
  reject_unknown_keys(root, "", {"deck", "combine", "set", "parameter"});
  DeckReader r(root);
  Study s;
  s.path = path;
  const auto deck = r.string("deck");
  if (!deck) throw InputError("deck", "", "the study needs its base deck (a path, relative to the study file)");
  if (deck->empty()) throw InputError("deck", "\"\"", "must name a deck file");
  fs::path d(*deck);
  if (d.is_relative()) d = fs::path(folder) / d;
  std::error_code ec;
  s.deck = fs::absolute(d, ec).lexically_normal().string();
  if (std::ifstream probe(s.deck); !probe) throw InputError("deck", "\"" + *deck + "\"", "cannot be read (" + s.deck + ")");

  const std::string combine = r.string("combine").value_or("grid");
  if (!parse_option(combine, s.combine)) {
    throw InputError("combine", "\"" + combine + "\"", "must be one of " + option_list<Combine>());
  }

  if (const toml::node* set = root.get("set")) {
    r.touch("set");
    const auto* a = set->as_array();
    if (!a) throw InputError("set", r.value_text("set"), "must be an array of \"key=value\" strings");
    for (std::size_t i = 0; i < a->size(); ++i) {
      const auto* str = a->get(i)->as_string();
      if (!str) throw InputError("set" + numerics::index_text(i), "", "must be a \"key=value\" string");
      s.fixed_sets.push_back(str->get());
    }
  }
  s.fixed_sets.insert(s.fixed_sets.end(), extra_sets.begin(), extra_sets.end());

  const int n = r.table_count("parameter");
  if (n == 0) {
    if (root.get("parameter")) throw InputError("parameter", r.value_text("parameter"), "must be [[parameter]] tables");
    throw InputError("parameter", "", "the study needs at least one [[parameter]] table");
  }
  const auto& tables = *root.get("parameter")->as_array();
  for (int i = 0; i < n; ++i) {
    const std::string k = "parameter." + std::to_string(i);
    const auto* table = tables.get(static_cast<std::size_t>(i))->as_table();
    reject_unknown_keys(*table, k + ".", {"key", "values", "from", "to", "count", "step", "spacing"});
    StudyParameter p;
    const auto key = r.string(k + ".key");
    if (!key) throw InputError(k + ".key", "", "each parameter needs the deck key it sets");
    if (!valid_key(*key)) throw InputError(k + ".key", "\"" + *key + "\"", "must be a dotted deck key (as for --set)");
    for (const auto& q : s.parameters) {
      if (q.key == *key) throw InputError(k + ".key", "\"" + *key + "\"", "is swept twice");
    }
    p.key = *key;
    if (const toml::node* values = table->get("values")) {
      r.touch(k + ".values");
      for (const char* other : {"from", "to", "count", "step", "spacing"}) {
        if (table->get(other)) throw InputError(k + "." + other, r.value_text(k + "." + other), "give either values or a range (from, to, count or step), not both");
      }
      const auto* a = values->as_array();
      if (!a || a->empty()) throw InputError(k + ".values", r.value_text(k + ".values"), "must be a non-empty array");
      if (static_cast<long long>(a->size()) > kMaxValues) throw InputError(k + ".values", "", "more than " + std::to_string(kMaxValues) + " values");
      for (const auto& v : *a) {
        auto [text, label] = value_text(v);
        p.values.push_back(std::move(text));
        p.labels.push_back(std::move(label));
      }
    } else {
      read_range(r, *table, k, p);
    }
    s.parameters.push_back(std::move(p));
  }

  if (s.combine == Combine::zip) {
    for (std::size_t i = 1; i < s.parameters.size(); ++i) {
      if (s.parameters[i].values.size() != s.parameters[0].values.size()) {
        const std::string k = "parameter." + std::to_string(i);
        throw InputError(k + (tables.get(i)->as_table()->get("values") ? ".values" : ".count"),
                         std::to_string(s.parameters[i].values.size()) + " values",
                         "zipped lists must have the same length: parameter.0 has " +
                             std::to_string(s.parameters[0].values.size()));
      }
    }
  } else {
    double total = 1.0;
    for (const auto& p : s.parameters) total *= static_cast<double>(p.values.size());
    if (total > static_cast<double>(kMaxCases)) {
      throw InputError("parameter", numerics::number_text(total) + " cases",
                       "a study has at most " + std::to_string(kMaxCases) + " cases");
    }
  }
  return s;
}

Study load_study(const std::string& path, const std::vector<std::string>& extra_sets) {
  toml::table root = read_toml_file(path, "STUDY");
  std::error_code ec;
  const fs::path folder = fs::absolute(fs::path(path), ec).parent_path();
  return parse_study(root, folder.string(), path, extra_sets);
}

}  // namespace vmbeam::app
