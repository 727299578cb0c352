// Typed, validated access to a TOML deck that remembers which keys were read.
#pragma once

#include <optional>
#include <set>
#include <string>
#include <vector>

#include <toml++/toml.h>

namespace vmbeam::app {

/// Reads values by dotted key ("body.I", "segment.1.E") with type and range checks, and
/// records every key it was asked for, so `reject_unknown()` can name any key the deck
/// has that nothing reads (a misspelt key must not be ignored silently).
class DeckReader {
 public:
  explicit DeckReader(const toml::table& root) : root_(root) {}

  bool has(const std::string& key) const;
  /// Whether the key holds a number (integer or float) or a string.
  bool is_number(const std::string& key) const;
  bool is_string(const std::string& key) const;
  /// The key's value as the deck writes it ("a table", "\"text\"", "3"), for messages.
  std::string value_text(const std::string& key) const;
  /// A number (integers accepted), finite and of a representable magnitude (see
  /// representable()); nullopt when absent.
  std::optional<double> number(const std::string& key);
  std::optional<long long> integer(const std::string& key);
  std::optional<bool> boolean(const std::string& key);
  std::optional<std::string> string(const std::string& key);
  std::optional<std::vector<double>> numbers(const std::string& key);

  /// Required variants: a missing key is an InputError naming it.
  double require_number(const std::string& key);

  /// Number of entries of an array of tables ([[segment]]), 0 when absent.
  int table_count(const std::string& key);
  /// Marks a table key as read (so its presence alone is not unknown).
  void touch(const std::string& key) { used_.insert(key); }

  /// Throws InputError for the first key present in the deck that was never read.
  void reject_unknown() const;

 private:
  const toml::node* find(const std::string& key) const;
  const toml::node& expect(const std::string& key, const char* what);

  const toml::table& root_;
  std::set<std::string> used_;
};

/// The TOML file at `path`, parsed; an InputError naming `key` (DECK, STUDY) and the path
/// when it cannot be read or is not valid TOML (with the parser's reason and line).
toml::table read_toml_file(const std::string& path, const std::string& key);

/// Every number a deck gives is finite and, unless 0, of a magnitude in
/// [kSmallestInput, kLargestInput]: in consistent units no physical input comes near these
/// bounds, while the squares and products the model forms of them (EA, EI/h^3, F^2 L/EA,
/// p/(R T)) stay finite and normal (double precision ends at 1.8e308 and 2.2e-308).
inline constexpr double kLargestInput = 1e150;
inline constexpr double kSmallestInput = 1e-150;

/// v, or an InputError naming key if it is not finite or outside those magnitudes.
double representable(const std::string& key, double v);

/// Positive-value checks used by every section: throw InputError naming key and value.
double positive(const std::string& key, double v);
double non_negative(const std::string& key, double v);
std::string format_value(double v);

/// Applies `--set key=value` overrides: the value is read as a TOML value (number,
/// boolean, array, quoted string) or, failing that, as a bare string; missing tables are
/// created, numeric path parts index arrays of tables.
void apply_override(toml::table& root, const std::string& assignment);

}  // namespace vmbeam::app
