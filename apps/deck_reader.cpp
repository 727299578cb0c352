#include "apps/deck_reader.h"

#include <cmath>
#include <cstdint>
#include <fstream>
#include <sstream>

#include "apps/input_error.h"
#include "numerics/number_text.h"

namespace vmbeam::app {

toml::table read_toml_file(const std::string& path, const std::string& key) {
  std::ifstream in(path);
  if (!in) throw InputError(key, path, "cannot be read");
  try {
    return toml::parse(in, path);
  } catch (const toml::parse_error& e) {
    std::ostringstream os;
    os << e.description() << " at line " << e.source().begin.line;
    throw InputError(key, path, "not valid TOML: " + os.str());
  }
}

namespace {

std::vector<std::string> split(const std::string& key) {
  std::vector<std::string> parts;
  std::stringstream ss(key);
  for (std::string p; std::getline(ss, p, '.');) parts.push_back(p);
  return parts;
}

bool is_index(const std::string& s) {
  return !s.empty() && s.find_first_not_of("0123456789") == std::string::npos;
}

// The value of an index part, saturated: an index too large for std::size_t (std::stoul
// threw out_of_range there) reads as SIZE_MAX, past the end of any array.
std::size_t index_value(const std::string& s) {
  std::size_t v = 0;
  for (const char c : s) {
    if (v > (SIZE_MAX - 9) / 10) return SIZE_MAX;
    v = 10 * v + static_cast<std::size_t>(c - '0');
  }
  return v;
}

std::string describe(const toml::node& n) {
  std::ostringstream os;
  if (n.is_table()) return "a table";
  if (n.is_array()) return "an array";
  n.visit([&](auto&& v) {
    if constexpr (toml::is_string<decltype(v)>) os << '"' << v.get() << '"';
    else if constexpr (toml::is_value<decltype(v)>) os << v.get();
  });
  return os.str();
}

// Every leaf key of the deck, dotted, with array-of-table entries indexed.
void collect(const toml::node& n, const std::string& prefix, std::vector<std::string>& out) {
  if (const auto* t = n.as_table()) {
    for (const auto& [k, v] : *t) collect(v, prefix.empty() ? std::string(k.str()) : prefix + "." + std::string(k.str()), out);
  } else if (const auto* a = n.as_array(); a && a->is_array_of_tables()) {
    for (std::size_t i = 0; i < a->size(); ++i) collect(*a->get(i), prefix + "." + std::to_string(i), out);
  } else {
    out.push_back(prefix);
  }
}

}  // namespace

std::string format_value(double v) { return numerics::number_text(v); }

double representable(const std::string& key, double v) {
  if (!std::isfinite(v)) throw InputError(key, format_value(v), "must be a finite number");
  const double a = std::abs(v);
  if (a != 0.0 && (a > kLargestInput || a < kSmallestInput)) {
    throw InputError(key, format_value(v),
                     "outside the magnitudes vmbeam computes with (0, or " + format_value(kSmallestInput) +
                         " to " + format_value(kLargestInput) +
                         "): the products and powers of such values over- or underflow");
  }
  return v;
}

double positive(const std::string& key, double v) {
  if (!std::isfinite(v)) throw InputError(key, format_value(v), "must be a finite number");
  if (!(v > 0.0)) throw InputError(key, format_value(v), "must be positive");
  return v;
}

double non_negative(const std::string& key, double v) {
  if (!std::isfinite(v)) throw InputError(key, format_value(v), "must be a finite number");
  if (!(v >= 0.0)) throw InputError(key, format_value(v), "must not be negative");
  return v;
}

const toml::node* DeckReader::find(const std::string& key) const {
  const toml::node* n = &root_;
  for (const std::string& p : split(key)) {
    if (const auto* t = n->as_table()) {
      n = t->get(p);
    } else if (const auto* a = n->as_array(); a && is_index(p)) {
      n = a->get(index_value(p));
    } else {
      return nullptr;
    }
    if (!n) return nullptr;
  }
  return n;
}

bool DeckReader::has(const std::string& key) const { return find(key) != nullptr; }

bool DeckReader::is_number(const std::string& key) const {
  const toml::node* n = find(key);
  return n && (n->is_floating_point() || n->is_integer());
}

bool DeckReader::is_string(const std::string& key) const {
  const toml::node* n = find(key);
  return n && n->is_string();
}

std::string DeckReader::value_text(const std::string& key) const {
  const toml::node* n = find(key);
  return n ? describe(*n) : std::string();
}

const toml::node& DeckReader::expect(const std::string& key, const char* what) {
  used_.insert(key);
  const toml::node* n = find(key);
  if (!n) throw InputError(key, "", "missing; " + std::string(what) + " expected");
  return *n;
}

std::optional<double> DeckReader::number(const std::string& key) {
  if (!has(key)) { used_.insert(key); return std::nullopt; }
  const toml::node& n = expect(key, "a number");
  if (auto d = n.value_exact<double>()) return representable(key, *d);
  if (auto i = n.value_exact<int64_t>()) return representable(key, static_cast<double>(*i));
  throw InputError(key, describe(n), "must be a number");
}

std::optional<long long> DeckReader::integer(const std::string& key) {
  if (!has(key)) { used_.insert(key); return std::nullopt; }
  const toml::node& n = expect(key, "an integer");
  if (auto i = n.value_exact<int64_t>()) return *i;
  throw InputError(key, describe(n), "must be an integer");
}

std::optional<bool> DeckReader::boolean(const std::string& key) {
  if (!has(key)) { used_.insert(key); return std::nullopt; }
  const toml::node& n = expect(key, "true or false");
  if (auto b = n.value_exact<bool>()) return *b;
  throw InputError(key, describe(n), "must be true or false");
}

std::optional<std::string> DeckReader::string(const std::string& key) {
  if (!has(key)) { used_.insert(key); return std::nullopt; }
  const toml::node& n = expect(key, "a string");
  if (auto s = n.value_exact<std::string>()) return *s;
  throw InputError(key, describe(n), "must be a string");
}

std::optional<std::vector<double>> DeckReader::numbers(const std::string& key) {
  if (!has(key)) { used_.insert(key); return std::nullopt; }
  const toml::node& n = expect(key, "an array of numbers");
  const auto* a = n.as_array();
  if (!a) throw InputError(key, describe(n), "must be an array of numbers");
  std::vector<double> out;
  for (const auto& e : *a) {
    const std::string element = key + numerics::index_text(out.size());
    if (auto d = e.value_exact<double>()) out.push_back(representable(element, *d));
    else if (auto i = e.value_exact<int64_t>()) out.push_back(representable(element, static_cast<double>(*i)));
    else throw InputError(key, describe(n), "must be an array of numbers");
  }
  return out;
}

double DeckReader::require_number(const std::string& key) {
  auto v = number(key);
  if (!v) throw InputError(key, "", "missing; a number is required");
  return *v;
}

int DeckReader::table_count(const std::string& key) {
  used_.insert(key);
  const toml::node* n = find(key);
  if (!n) return 0;
  const auto* a = n->as_array();
  if (!a || !a->is_array_of_tables()) throw InputError(key, describe(*n), "must be an array of tables [[" + key + "]]");
  return static_cast<int>(a->size());
}

void DeckReader::reject_unknown() const {
  std::vector<std::string> keys;
  collect(root_, "", keys);
  for (const std::string& k : keys) {
    if (!used_.count(k)) {
      // An empty table or a whole table given where a value was expected. A key part that is
      // empty or holds a dot (a quoted TOML key) has no dotted path back to its node.
      const toml::node* n = find(k);
      throw InputError(k, n ? describe(*n) : "", "unknown key");
    }
  }
}

void apply_override(toml::table& root, const std::string& assignment) {
  const auto eq = assignment.find('=');
  if (eq == std::string::npos || eq == 0) {
    throw InputError("--set", assignment, "expected key=value");
  }
  const std::string key = assignment.substr(0, eq);
  const std::string text = assignment.substr(eq + 1);
  toml::table parsed;
  bool ok = true;
  try {
    parsed = toml::parse("v = " + text);
  } catch (const toml::parse_error&) {
    ok = false;
  }
  const auto parts = split(key);
  toml::node* n = &root;
  for (std::size_t i = 0; i + 1 < parts.size(); ++i) {
    const std::string& p = parts[i];
    if (auto* t = n->as_table()) {
      if (!t->get(p)) t->insert(p, toml::table{});
      n = t->get(p);
    } else if (auto* a = n->as_array(); a && is_index(p) && index_value(p) < a->size()) {
      n = a->get(index_value(p));
    } else {
      throw InputError(key, text, "no such table in the deck");
    }
  }
  auto* t = n->as_table();
  if (!t) throw InputError(key, text, "no such table in the deck");
  if (ok && parsed.get("v")) {
    parsed.get("v")->visit([&](auto&& v) { t->insert_or_assign(parts.back(), v); });
  } else {
    t->insert_or_assign(parts.back(), text);
  }
}

}  // namespace vmbeam::app
