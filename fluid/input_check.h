// Input validation shared by the fluid library: every refusal is a numerics::ParameterError.
#pragma once

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "numerics/number_text.h"
#include "numerics/parameter_error.h"

namespace vmbeam::fluid::detail {

using Index = std::optional<std::size_t>;
using numerics::RelatedParameter;

/// Throws numerics::ParameterError(parameter, value, reason, index, related); "{k}" in the
/// reason stands for related[k].
[[noreturn]] void fail(const std::string& parameter, double value, const std::string& reason,
                       Index index = std::nullopt, std::vector<RelatedParameter> related = {});
/// The same for a value that is not a number (a count, a missing function); value may be "".
[[noreturn]] void fail_text(const std::string& parameter, const std::string& value,
                            const std::string& reason, Index index = std::nullopt,
                            std::vector<RelatedParameter> related = {});

/// A parameter named in a reason, with its value as the shortest exact decimal.
RelatedParameter related(const std::string& parameter, double value, Index index = std::nullopt);

// The checks take the name as a string_view: they run inside time steps (end forces, gas
// state), where building a std::string for a passing check would allocate.

/// Throws unless value is finite.
void require_finite(std::string_view parameter, double value, Index index = std::nullopt);
/// Throws unless value is finite and > 0.
void require_positive(std::string_view parameter, double value, Index index = std::nullopt);
/// Throws unless value is finite and >= 0.
void require_non_negative(std::string_view parameter, double value, Index index = std::nullopt);

}  // namespace vmbeam::fluid::detail
