#include "numerics/number_text.h"

#include <fmt/format.h>

namespace vmbeam::numerics {

std::string number_text(double x) { return fmt::format("{}", x); }

std::string index_text(std::size_t i) { return fmt::format("[{}]", i); }

}  // namespace vmbeam::numerics
