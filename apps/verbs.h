// The program's verbs: each takes a validated deck and its options and returns an exit code.
#pragma once

#include <optional>
#include <stdexcept>

#include "apps/deck.h"
#include "apps/output_target.h"

namespace vmbeam::app {

/// The command line's options, parsed and checked once by main() before any verb runs.
struct VerbOptions {
  bool json = false;      ///< print the summary as one JSON object on stdout
  double time = -1.0;     ///< modes: frozen time, finite and >= 0 (< 0: the deck's modes.time)
  int count = -1;         ///< modes: flexible modes wanted, >= 1 (< 0: the deck's modes.count)
  std::optional<OutputTarget> out;  ///< run, series, compare (and modes with -o): the checked -o folder
  /// The output folder of a verb that writes one.
  const OutputTarget& output() const {
    if (!out) throw std::logic_error("this verb has no output folder");
    return *out;
  }
};

int verb_check(const Deck& deck, const VerbOptions& opt);
int verb_modes(const Deck& deck, const VerbOptions& opt);
int verb_run(const Deck& deck, const VerbOptions& opt);
int verb_series(const Deck& deck, const VerbOptions& opt);
int verb_compare(const Deck& deck, const VerbOptions& opt);

}  // namespace vmbeam::app
