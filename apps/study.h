// A parameter study: a base deck and the --set overrides of each case (a full grid or zipped lists).
#pragma once

#include <array>
#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include <toml++/toml.h>

#include "apps/options.h"

namespace vmbeam::app {

/// study `combine`: how the parameters' values make cases.
enum class Combine {
  grid,  ///< every combination; the first parameter varies slowest (nested loops in file order)
  zip,   ///< the i-th values of every parameter together; the lists have the same length
};

template <>
struct OptionNames<Combine> {
  static constexpr std::array<std::pair<Combine, std::string_view>, 2> table{
      {{Combine::grid, "grid"}, {Combine::zip, "zip"}}};
};

/// One swept deck key and the values it takes.
struct StudyParameter {
  std::string key;                  ///< the deck key, as for --set ("body.I", "segment.1.E")
  std::vector<std::string> values;  ///< each value as TOML text for --set ("92.79", "\"hht\"")
  std::vector<std::string> labels;  ///< each value as study.csv shows it (strings unquoted)
};

/// One case: its number and the overrides that make its deck from the base deck.
struct StudyCase {
  std::size_t index = 0;
  std::vector<std::size_t> value_index;  ///< per parameter: which of its values
  std::vector<std::string> sets;         ///< every override in order: the fixed ones, then one per parameter
};

/// A validated study file (docs/sweep.md has every key).
struct Study {
  std::string path;                       ///< the study file as given
  std::string deck;                       ///< the base deck, absolute
  Combine combine = Combine::grid;
  std::vector<std::string> fixed_sets;    ///< `set` of the study, then the command line's --set
  std::vector<StudyParameter> parameters;

  /// Number of cases: the product (grid) or the common length (zip) of the value lists.
  std::size_t case_count() const;
  /// Case i of case_count(), in the documented order.
  StudyCase make_case(std::size_t i) const;
  /// The folder name of case i: "case_" and the index, zero-padded to at least 4 digits.
  std::string case_name(std::size_t i) const;
};

/// The most cases one study may have (a grid multiplies quickly; each case is a folder).
inline constexpr std::size_t kMaxCases = 100000;

/// Validates a study table; relative deck paths are taken from `folder` (the study file's).
/// `extra_sets` (the command line's --set) apply to every case after the study's `set`.
/// Throws InputError naming the study key ("parameter.1.count") and value.
Study parse_study(const toml::table& root, const std::string& folder, const std::string& path,
                  const std::vector<std::string>& extra_sets);
/// Reads and validates a study file (InputError "STUDY" if it cannot be read or parsed).
Study load_study(const std::string& path, const std::vector<std::string>& extra_sets);

}  // namespace vmbeam::app
