// Numbers as text for messages: the shortest decimal that reads back as the number.
#pragma once

#include <cstddef>
#include <string>

namespace vmbeam::numerics {

/// The shortest decimal text that reads back exactly as x ("36.4", "2000", "1e-08",
/// "1e+300", "nan", "inf"): never the 309 digits that std::to_string prints for 1e308.
std::string number_text(double x);

/// "[i]": the suffix that names element i of an array parameter or key.
std::string index_text(std::size_t i);

}  // namespace vmbeam::numerics
