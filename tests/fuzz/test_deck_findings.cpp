// Inputs the deck fuzzer (tests/fuzz/fuzz_deck.cpp) found, each with the answer the program
// must give: an InputError naming the key (exit 2), never another exception (exit 1).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include <toml++/toml.h>

#include "apps/deck.h"
#include "apps/input_error.h"

namespace vmbeam::app {
namespace {

// Two [[segment]] tables, the smallest deck with an array of tables to index.
constexpr const char* kTwoSegments = R"(
[[segment]]
length = 60.0
E = 30.0e6
area = 9.0
I = 110.0
case_mass = 0.0025
grain = { m0 = 0.013, burn_rate = 0.005 }

[[segment]]
length = 40.0
E = 30.0e6
area = 6.0
I = 75.0
case_mass = 0.0020

[flow]
flow_area = 36.4
throat_area = 18.2
chamber_pressure = 2000
)";

// The InputError that parse_deck throws for the deck text with overrides (a test failure if
// it throws something else or nothing).
InputError input_error(const std::string& text, const std::vector<std::string>& overrides) {
  try {
    parse_deck(toml::parse(text), overrides);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError";
  return InputError("", "", "");
}

TEST(FuzzDeckFindings, TheDeckItselfIsValid) {
  const Deck d = parse_deck(toml::parse(kTwoSegments), {"segment.1.E=2.9e7"});
  ASSERT_EQ(d.segments.size(), 2u);
  EXPECT_EQ(d.segments[1].E, 2.9e7);
}

// `--set` with an array index beyond std::stoul's range ended as "vmbeam: failed: stoul" with
// exit 1: it is an index to a [[segment]] that does not exist.
TEST(FuzzDeckFindings, HugeArrayIndexInSetNamesTheKey) {
  for (const std::string index : {"99999999999999999999", "18446744073709551616",
                                  "18446744073709551615", "2"}) {
    const std::string key = "segment." + index + ".E";
    const InputError e = input_error(kTwoSegments, {key + "=1"});
    EXPECT_EQ(e.key(), key);
    EXPECT_NE(std::string(e.what()).find("no such table"), std::string::npos) << e.what();
  }
}

// A key whose dotted path does not lead back to its node (an empty part from `--set .a.b=1`,
// or a quoted TOML key holding a dot) made reject_unknown() dereference a null node (UBSan:
// reference binding to null pointer, deck_reader.cpp). It is an unknown key.
TEST(FuzzDeckFindings, KeyWithEmptyOrDottedPartIsUnknown) {
  const InputError empty_part = input_error(kTwoSegments, {".]flow.nozzle=1"});
  EXPECT_NE(std::string(empty_part.what()).find("unknown key"), std::string::npos)
      << empty_part.what();
  const InputError dotted = input_error(std::string(kTwoSegments) + "\n[solver]\n\"t.end\" = 1\n", {});
  EXPECT_EQ(dotted.key(), "solver.t.end");
  EXPECT_NE(std::string(dotted.what()).find("unknown key"), std::string::npos) << dotted.what();
}

}  // namespace
}  // namespace vmbeam::app
