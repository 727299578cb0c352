// A grain tabulated in body coordinate and time, m_prop(x, t) bilinear between the entries.
#pragma once

#include <vector>

#include "fem/grain.h"

namespace vmbeam::fem {

/// m_prop(x, t) from a table: strictly increasing body coordinates x covering the segment,
/// strictly increasing times t from 0, one row of values per time (mass per length, >= 0,
/// non-increasing in time at every x, the last row zero); bilinear in between, zero after
/// the last time. The rate is the table's: piecewise constant in t between rows, linear in x.
/// The x entries are breakpoints (m_prop has a kink there), so every integral of m_prop over
/// a piece between them is exact with two or more Gauss points.
class TableGrain final : public Grain {
 public:
  /// Validates the table against the segment [x_aft, x_fwd]; throws numerics::ParameterError
  /// naming "x", "t", "mass" (a row: index i) or "mass[i]" (an entry: index j).
  TableGrain(std::vector<double> x, std::vector<double> t, const std::vector<std::vector<double>>& mass,
             double x_aft, double x_fwd);
  double mass(double x, double t) const override;
  /// mass() at every point with the time row found once and the x entries walked from
  /// the previous point's (forward for increasing points).
  void mass_at(std::span<const double> x, double t, std::span<double> m) const override;
  /// A sampler that keeps each point's x interval and the two time rows at the points
  /// (formed again when t moves to another row interval), so that a time inside the
  /// interval costs (1 - b) r_i + b r_i+1 per point: the doubles of mass().
  std::unique_ptr<GrainPointSampler> point_sampler(std::vector<double> x) const override;
  double rate(double x, double t) const override;
  /// The first time the row is zero all over the segment.
  double burnout_time() const override { return burnout_; }
  double next_breakpoint(double x, double t) const override;
  /// The first time the row is zero somewhere on the segment.
  double depletion_time() const override { return depletion_; }

  const std::vector<double>& x() const { return x_; }
  const std::vector<double>& t() const { return t_; }

 private:
  class PointSampler;
  // Row i of the table at x (linear between the x entries, end values outside).
  double row(std::size_t i, double x) const;
  // The row interval of mass() at time t: i with t_i <= t < t_i+1 (0 < t < t_last).
  std::size_t time_interval(double t) const;

  std::vector<double> x_, t_;
  std::vector<double> m_;  // row-major, t_.size() rows of x_.size() values
  double x_aft_, x_fwd_;
  double burnout_ = 0.0, depletion_ = 0.0;
};

}  // namespace vmbeam::fem
