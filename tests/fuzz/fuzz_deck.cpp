// libFuzzer target over the deck reader: TOML text and `--set` overrides into parse_deck.
//
// An input is the deck text, optionally followed by overrides, each introduced by a NUL byte
// (which valid TOML never contains): "DECK\0key=value\0key=value". What the program would do
// with it decides the outcome: text that is not TOML or a deck that parse_deck refuses with an
// InputError is the expected "exit 2"; any other exception escapes, and libFuzzer reports it
// (std::terminate) like a crash, a hang (-timeout) or a sanitizer report.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include <toml++/toml.h>

#include "apps/deck.h"
#include "apps/input_error.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view input(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> parts;
  std::size_t begin = 0;
  for (;;) {
    const std::size_t end = input.find('\0', begin);
    parts.emplace_back(input.substr(begin, end == std::string_view::npos ? end : end - begin));
    if (end == std::string_view::npos) break;
    begin = end + 1;
  }
  const std::vector<std::string> overrides(parts.begin() + 1, parts.end());
  toml::table root;
  try {
    root = toml::parse(std::string_view(parts[0]), std::string_view("fuzz.toml"));
  } catch (const toml::parse_error&) {
    return 0;  // load_deck: InputError "not valid TOML", exit 2
  }
  try {
    vmbeam::app::parse_deck(std::move(root), overrides, "fuzz.toml");
  } catch (const vmbeam::app::InputError&) {
    // exit 2: the expected answer to bad input
  }
  return 0;
}
