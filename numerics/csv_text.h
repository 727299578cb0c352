// Numbers as CSV text for output rows: printf's %.<precision>g digits without a stream.
#pragma once

#include <cstddef>
#include <span>

namespace vmbeam::numerics {

/// Room enough for one number of general_text at any precision up to 17.
inline constexpr std::size_t general_text_max = 32;

/// Writes x at `precision` significant digits (1 to 17) into [first, first +
/// general_text_max) and returns the end: the text of printf's "%.<precision>g", which is
/// what a std::ostream at that precision prints with the default float format, by
/// std::to_chars (no locale, no allocation).
char* general_text(char* first, double x, int precision);

/// Writes the values as one CSV line ("v0,v1,...,vn\n") at `precision` digits into `out`,
/// which holds at least values.size() * (general_text_max + 1) + 1 chars; returns the end.
char* csv_line_text(char* out, std::span<const double> values, int precision);

}  // namespace vmbeam::numerics
