// The vmbeam program: parses and checks the command line, loads the deck and runs a verb.
#include <CLI/CLI.hpp>
#include <fmt/core.h>

#include <array>
#include <charconv>
#include <cmath>
#include <exception>
#include <limits>
#include <optional>
#include <string>
#include <string_view>

#include "apps/deck.h"
#include "apps/input_error.h"
#include "apps/interrupt.h"
#include "apps/verbs.h"
#include "apps/verb_sweep.h"

namespace {

using namespace vmbeam::app;

constexpr std::array<std::string_view, 6> verbs = {"check", "modes", "run", "series", "compare", "sweep"};

// The options as text: CLI11 would read "nan" as a number and print its range checks with
// the 309 digits of DBL_MAX, so the values are read and checked here, with messages that
// name the option.
struct RawOptions {
  std::string deck, time, count, out;
  std::vector<std::string> sets;
};

// from_chars reads no leading '+', which people write.
const char* number_start(const std::string& text) {
  return text.size() > 1 && text[0] == '+' && text[1] != '-' ? text.data() + 1 : text.data();
}

double parse_time(const std::string& text) {
  double v = 0.0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(number_start(text), end, v);
  if (ec != std::errc() || p != end || !std::isfinite(v) || v < 0.0)
    throw InputError("--time", text, "must be a finite time >= 0");
  return v;
}

int parse_count(const std::string& text) {
  long v = 0;
  const char* end = text.data() + text.size();
  const auto [p, ec] = std::from_chars(number_start(text), end, v);
  if (ec != std::errc() || p != end || v < 1 || v > std::numeric_limits<int>::max())
    throw InputError("--count", text, "must be a whole number of modes >= 1");
  return static_cast<int>(v);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"vmbeam: finite-element dynamics of variable-mass slender elastic bodies"};
  app.require_subcommand(1);
  RawOptions raw;
  VerbOptions opt;

  auto add_common = [&](CLI::App* sub) {
    sub->add_option("DECK", raw.deck, "input deck (TOML)")->required();
    sub->add_option("--set", raw.sets, "override a deck key: --set key=value (repeatable)");
    sub->add_flag("--json", opt.json, "print the summary as one JSON object on stdout");
  };
  auto add_out = [&](CLI::App* sub) {
    return sub->add_option("-o,--out", raw.out, "output folder (default ./out)");
  };
  auto* check = app.add_subcommand("check", "validate a deck and print derived quantities");
  add_common(check);
  auto* modes = app.add_subcommand("modes", "frozen-time frequencies");
  add_common(modes);
  auto* time = modes->add_option("--time", raw.time, "frozen time (default modes.time)");
  auto* count = modes->add_option("--count", raw.count, "flexible modes per field (default modes.count)");
  auto* modes_out = modes->add_option("-o,--out", raw.out, "write the mode shapes into this folder");
  auto* run = app.add_subcommand("run", "the FE transient");
  add_common(run);
  add_out(run);
  auto* series = app.add_subcommand("series", "the paper's series solution on the same deck");
  add_common(series);
  add_out(series);
  auto* compare = app.add_subcommand("compare", "FE transient against the series, with error measures");
  add_common(compare);
  add_out(compare);

  // CLI11 reports a mistyped verb as an unexpected argument without naming it as the verb.
  if (argc > 1 && argv[1][0] != '-') {
    const std::string_view verb = argv[1];
    bool known = false;
    for (const auto v : verbs) known = known || v == verb;
    if (!known) {
      fmt::print(stderr, "vmbeam: error: unknown verb \"{}\": expected check, modes, run, series, compare or sweep\n", verb);
      return 2;
    }
  }
  app.add_subcommand("sweep", "a parameter study: vmbeam sweep STUDY [-o DIR] [-j N] (see vmbeam sweep --help)");
  if (argc > 1 && std::string_view(argv[1]) == "sweep") return sweep_main(argc, argv);  // parses its own options
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e) == 0 ? 0 : 2;
  }

  try {
    // Every option is checked before the deck is read, and the output path before any work.
    if (*time) opt.time = parse_time(raw.time);
    if (*count) opt.count = parse_count(raw.count);
    if (run->parsed() || series->parsed() || compare->parsed() || *modes_out) opt.out.emplace(raw.out);
    const Deck deck = load_deck(raw.deck, raw.sets);
    if (check->parsed()) return verb_check(deck, opt);
    if (modes->parsed()) return verb_modes(deck, opt);
    if (run->parsed()) return verb_run(deck, opt);
    if (series->parsed()) return verb_series(deck, opt);
    if (compare->parsed()) return verb_compare(deck, opt);
  } catch (const Interrupted& e) {
    fmt::print(stderr, "vmbeam: {}; nothing written to {}\n", e.what(), opt.out ? opt.out->given() : "");
    return e.exit_status();
  } catch (const InputError& e) {
    fmt::print(stderr, "vmbeam: error: {}\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    fmt::print(stderr, "vmbeam: failed: {}\n", e.what());
    return 1;
  }
  return 2;
}
