#include "fem/table_grain.h"

#include <algorithm>
#include <cmath>
#include <string>

#include "numerics/number_text.h"
#include "numerics/parameter_error.h"

namespace vmbeam::fem {

namespace {

using numerics::ParameterError;
using numerics::number_text;

void require_increasing(const std::vector<double>& v, const char* name) {
  if (v.size() < 2) {
    throw ParameterError(name, std::to_string(v.size()) + (v.size() == 1 ? " entry" : " entries"),
                         "needs at least two entries");
  }
  for (std::size_t k = 1; k < v.size(); ++k) {
    if (!(v[k] > v[k - 1])) {
      throw ParameterError(name, v[k], "must increase strictly (the entry before is " + number_text(v[k - 1]) + ")", k);
    }
  }
}

}  // namespace

TableGrain::TableGrain(std::vector<double> x, std::vector<double> t,
                       const std::vector<std::vector<double>>& mass, double x_aft, double x_fwd)
    : x_(std::move(x)), t_(std::move(t)), x_aft_(x_aft), x_fwd_(x_fwd) {
  require_increasing(x_, "x");
  // Round-off of the segment ends (sums of segment lengths) is not a gap in the table.
  const double slack = 1e-12 * std::max({std::abs(x_aft), std::abs(x_fwd), x_fwd - x_aft});
  if (x_.front() > x_aft + slack) {
    throw ParameterError("x", x_.front(), "does not cover the segment: its aft end is at x = " + number_text(x_aft), 0);
  }
  if (x_.back() < x_fwd - slack) {
    throw ParameterError("x", x_.back(), "does not cover the segment: its forward end is at x = " + number_text(x_fwd),
                         x_.size() - 1);
  }
  if (t_.empty() || t_.front() != 0.0) {
    throw ParameterError("t", t_.empty() ? std::string() : number_text(t_.front()), "must start at 0", 0);
  }
  require_increasing(t_, "t");
  if (mass.size() != t_.size()) {
    throw ParameterError("mass", std::to_string(mass.size()) + " rows",
                         "must have one row per entry of {0}", std::nullopt,
                         {{"t", std::to_string(t_.size()) + " entries"}});
  }
  const std::size_t nx = x_.size();
  m_.reserve(t_.size() * nx);
  for (std::size_t i = 0; i < mass.size(); ++i) {
    const std::string row_name = "mass" + numerics::index_text(i);
    if (mass[i].size() != nx) {
      throw ParameterError("mass", std::to_string(mass[i].size()) + " values",
                           "must have one value per entry of {0}", i,
                           {{"x", std::to_string(nx) + " entries"}});
    }
    for (std::size_t j = 0; j < nx; ++j) {
      const double v = mass[i][j];
      if (!std::isfinite(v) || v < 0.0) throw ParameterError(row_name, v, "must be a finite mass per length >= 0", j);
      if (i > 0 && v > mass[i - 1][j]) {
        throw ParameterError(row_name, v,
                             "more than the " + number_text(mass[i - 1][j]) + " of the row before: the propellant "
                             "can only burn (non-increasing in time at every x)", j);
      }
      if (i + 1 == mass.size() && v != 0.0) {
        throw ParameterError(row_name, v,
                             "the last row must be zero: m_prop is zero after the last time, and a jump to zero "
                             "would be an unbounded mass flow", j);
      }
      m_.push_back(v);
    }
  }
  // Burnout and depletion over the segment: a row is linear in x between entries, so its
  // extremes on the segment are at the entries inside it and at the segment's ends.
  burnout_ = t_.back();
  depletion_ = t_.back();
  for (std::size_t i = t_.size(); i-- > 0;) {
    double lo = std::min(row(i, x_aft_), row(i, x_fwd_));
    double hi = std::max(row(i, x_aft_), row(i, x_fwd_));
    for (std::size_t j = 0; j < nx; ++j) {
      if (x_[j] > x_aft_ && x_[j] < x_fwd_) {
        lo = std::min(lo, m_[i * nx + j]);
        hi = std::max(hi, m_[i * nx + j]);
      }
    }
    // Rows do not increase in time, so the first zero row is found walking backwards.
    if (hi == 0.0) burnout_ = t_[i];
    if (lo == 0.0) depletion_ = t_[i];
  }
}

double TableGrain::row(std::size_t i, double x) const {
  const std::size_t nx = x_.size();
  const double* r = &m_[i * nx];
  if (x <= x_.front()) return r[0];
  if (x >= x_.back()) return r[nx - 1];
  const std::size_t j = static_cast<std::size_t>(std::upper_bound(x_.begin(), x_.end(), x) - x_.begin()) - 1;
  const double a = (x - x_[j]) / (x_[j + 1] - x_[j]);
  return (1.0 - a) * r[j] + a * r[j + 1];
}

std::size_t TableGrain::time_interval(double t) const {
  return static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
}

double TableGrain::mass(double x, double t) const {
  if (t <= 0.0) return row(0, x);
  if (t >= t_.back()) return 0.0;
  const std::size_t i = time_interval(t);
  const double b = (t - t_[i]) / (t_[i + 1] - t_[i]);
  return (1.0 - b) * row(i, x) + b * row(i + 1, x);
}

void TableGrain::mass_at(std::span<const double> x, double t, std::span<double> m) const {
  const std::size_t n = x.size(), nx = x_.size();
  if (t >= t_.back() && !(t <= 0.0)) {
    std::fill(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(n), 0.0);
    return;
  }
  // The row pair and weight of mass(): row i alone before t = 0.
  std::size_t i = 0;
  double b = 0.0;
  const bool first_row = t <= 0.0;
  if (!first_row) {
    i = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
    b = (t - t_[i]) / (t_[i + 1] - t_[i]);
  }
  const double* r = &m_[i * nx];
  const double* s = first_row ? r : r + nx;
  std::size_t j = 0;  // x_[j] <= x < x_[j + 1] for the last interior point
  for (std::size_t k = 0; k < n; ++k) {
    const double xk = x[k];
    double ri, si;  // row(i, x) and row(i + 1, x), as row() forms them
    if (xk <= x_.front()) {
      ri = r[0];
      si = s[0];
    } else if (xk >= x_.back()) {
      ri = r[nx - 1];
      si = s[nx - 1];
    } else {
      while (j > 0 && xk < x_[j]) --j;
      while (xk >= x_[j + 1]) ++j;
      const double a = (xk - x_[j]) / (x_[j + 1] - x_[j]);
      ri = (1.0 - a) * r[j] + a * r[j + 1];
      si = (1.0 - a) * s[j] + a * s[j + 1];
    }
    m[k] = first_row ? ri : (1.0 - b) * ri + b * si;
  }
}

// Each point's x interval j and weight a, fixed with the points, so that a row at the points
// is (1 - a) r_j + a r_j+1 (the end values outside the table as a = 0 at the first interval
// and a = 1 at the last: the same doubles as row()); the two rows of the current time
// interval at the points, formed again only when t leaves it.
class TableGrain::PointSampler final : public GrainPointSampler {
 public:
  PointSampler(const TableGrain& g, std::vector<double> x) : g_(g), j_(x.size()), a_(x.size()), r_(x.size()), s_(x.size()) {
    const std::vector<double>& xs = g.x_;
    const std::size_t nx = xs.size();
    for (std::size_t k = 0; k < x.size(); ++k) {
      if (x[k] <= xs.front()) {
        j_[k] = 0;
        a_[k] = 0.0;
      } else if (x[k] >= xs.back()) {
        j_[k] = nx - 2;
        a_[k] = 1.0;
      } else {
        const std::size_t j = static_cast<std::size_t>(std::upper_bound(xs.begin(), xs.end(), x[k]) - xs.begin()) - 1;
        j_[k] = j;
        a_[k] = (x[k] - xs[j]) / (xs[j + 1] - xs[j]);  // row()'s weight
      }
    }
  }
  std::size_t size() const override { return j_.size(); }
  void mass_at(double t, std::span<double> m) override {
    const std::vector<double>& ts = g_.t_;
    const std::size_t n = j_.size();
    if (t >= ts.back() && !(t <= 0.0)) {
      std::fill(m.begin(), m.begin() + static_cast<std::ptrdiff_t>(n), 0.0);
      return;
    }
    if (t <= 0.0) {  // row 0 alone, as mass()
      form(0);
      std::copy(r_.begin(), r_.end(), m.begin());
      return;
    }
    // mass()'s interval: the cached one when t is still inside it.
    if (!(interval_ < ts.size() - 1 && ts[interval_] <= t && t < ts[interval_ + 1])) form(g_.time_interval(t));
    const std::size_t i = interval_;
    const double b = (t - ts[i]) / (ts[i + 1] - ts[i]);
    const double c = 1.0 - b;
    const double* r = r_.data();
    const double* s = s_.data();
    double* out = m.data();
    for (std::size_t k = 0; k < n; ++k) out[k] = c * r[k] + b * s[k];
  }

 private:
  // Rows i and i + 1 at the points (row i + 1 is row i's for the last row).
  void form(std::size_t i) {
    if (i == interval_) return;
    const std::size_t nx = g_.x_.size();
    const double* ri = &g_.m_[i * nx];
    const double* si = i + 1 < g_.t_.size() ? ri + nx : ri;
    for (std::size_t k = 0; k < j_.size(); ++k) {
      const std::size_t j = j_[k];
      const double a = a_[k];
      r_[k] = (1.0 - a) * ri[j] + a * ri[j + 1];
      s_[k] = (1.0 - a) * si[j] + a * si[j + 1];
    }
    interval_ = i;
  }

  const TableGrain& g_;
  std::vector<std::size_t> j_;
  std::vector<double> a_, r_, s_;
  std::size_t interval_ = static_cast<std::size_t>(-1);  // none formed yet
};

std::unique_ptr<GrainPointSampler> TableGrain::point_sampler(std::vector<double> x) const {
  return std::make_unique<PointSampler>(*this, std::move(x));
}

double TableGrain::rate(double x, double t) const {
  if (t < 0.0 || t >= t_.back()) return 0.0;
  const std::size_t i = static_cast<std::size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
  return (row(i + 1, x) - row(i, x)) / (t_[i + 1] - t_[i]);
}

double TableGrain::next_breakpoint(double x, double /*t*/) const {
  const auto it = std::upper_bound(x_.begin(), x_.end(), x);
  return it == x_.end() ? std::numeric_limits<double>::infinity() : *it;
}

}  // namespace vmbeam::fem
