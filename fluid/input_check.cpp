#include "fluid/input_check.h"

#include <cmath>

namespace vmbeam::fluid::detail {

void fail(const std::string& parameter, double value, const std::string& reason, Index index,
          std::vector<RelatedParameter> related) {
  throw numerics::ParameterError(parameter, value, reason, index, std::move(related));
}

void fail_text(const std::string& parameter, const std::string& value, const std::string& reason,
               Index index, std::vector<RelatedParameter> related) {
  throw numerics::ParameterError(parameter, value, reason, index, std::move(related));
}

RelatedParameter related(const std::string& parameter, double value, Index index) {
  return {parameter, numerics::number_text(value), index};
}

void require_finite(std::string_view parameter, double value, Index index) {
  if (!std::isfinite(value)) fail(std::string(parameter), value, "must be a finite number", index);
}

void require_positive(std::string_view parameter, double value, Index index) {
  require_finite(parameter, value, index);
  if (!(value > 0.0)) fail(std::string(parameter), value, "must be > 0", index);
}

void require_non_negative(std::string_view parameter, double value, Index index) {
  require_finite(parameter, value, index);
  if (value < 0.0) fail(std::string(parameter), value, "must be >= 0", index);
}

}  // namespace vmbeam::fluid::detail
