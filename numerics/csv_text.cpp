#include "numerics/csv_text.h"

#include <charconv>
#include <stdexcept>
#include <system_error>

namespace vmbeam::numerics {

char* general_text(char* first, double x, int precision) {
  // C++20 [charconv.to.chars]: with a precision the text is printf's in the C locale, so
  // the digits are the stream's. 17 digits of a double fit in general_text_max.
  const std::to_chars_result r =
      std::to_chars(first, first + general_text_max, x, std::chars_format::general, precision);
  if (r.ec != std::errc()) throw std::logic_error("general_text: buffer too small");
  return r.ptr;
}

char* csv_line_text(char* out, std::span<const double> values, int precision) {
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) *out++ = ',';
    out = general_text(out, values[i], precision);
  }
  *out++ = '\n';
  return out;
}

}  // namespace vmbeam::numerics
