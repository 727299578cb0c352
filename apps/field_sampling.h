// Samples of the transient for output: history rows, nodal shapes, elongation extrema.
#pragma once

#include <nlohmann/json.hpp>
#include <array>
#include <ostream>
#include <string>
#include <vector>

#include "dynamics/rocket_transient.h"

namespace vmbeam::app {

/// One history.csv row (README documents the columns).
struct HistoryRow {
  double t, mass_total, X, Xdot, Xddot, thrust, pressure;
  double u_aft, u_mid, u_fwd, elongation;
  double y_aft, y_mid, y_fwd;
  double P_aft, P_mid, P_fwd;
  double energy;
  double x_cm;  ///< centre of mass from the case's geometric centre, deformed body
};

std::string history_header();
HistoryRow sample_history(const dyn::TransientView& v);
/// The row's values in history_header's column order: the one place that order is kept.
std::array<double, 19> history_values(const HistoryRow& r);
void write_history_row(std::ostream& os, const HistoryRow& r);
/// Rows t, x, u, y, P at every node (P the mean of the adjacent elements' EA u_x).
void write_shape(std::ostream& os, const dyn::TransientView& v);

/// Elastic axial displacement at body coordinate x (linear interpolation of the bar).
double axial_at(const fem::Mesh& mesh, const Eigen::VectorXd& u, double x);
/// Elastic lateral deflection at x (Hermite interpolation of the beam).
double lateral_at(const fem::Mesh& mesh, const Eigen::VectorXd& y, double x);

/// The elongation's extremes and its cycles. From rest the elongation is nearly a triangle
/// wave about the static value (the odd modes' amplitudes fall as 1/i^2), whose corners the
/// discretization rounds and ripples; so cycles are found from crossings of the static
/// level, with a hysteresis of a quarter of it, and the time of a cycle's maximum is the
/// midpoint of the up- and down-crossing around it (exact for a symmetric peak, and
/// insensitive to the ripple at the corner).
class ElongationTracker {
 public:
  explicit ElongationTracker(double static_elongation) : level_(static_elongation) {}
  void add(double t, double e);
  /// Times of the cycle maxima (one per completed up-and-down pair of crossings).
  const std::vector<double>& maxima_times() const { return maxima_; }
  /// Times of the upward crossings of the static level.
  const std::vector<double>& up_crossings() const { return up_; }
  /// {min, max, max_over_static, cycles, maxima_times (first 100), first_period, last_period}.
  nlohmann::json json() const;

 private:
  double level_;
  double min_ = 1e300, max_ = -1e300;
  double t_prev_ = 0.0, e_prev_ = 0.0;
  bool has_prev_ = false;
  bool above_ = false;   // the last counted crossing was upward
  bool armed_ = true;    // the signal has left the hysteresis band since that crossing
  std::vector<double> up_, maxima_;
};

/// Prints the first and last elongation periods of an ElongationTracker::json() object.
void print_periods(const nlohmann::json& elongation);

}  // namespace vmbeam::app
