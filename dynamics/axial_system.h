// The axial field of the burning rocket as a second-order system (paper 5.9, 3.39, 6.7-6.8).
#pragma once

#include <utility>

#include "dynamics/field_system.h"
#include "dynamics/rocket_loads.h"

namespace vmbeam::dyn {

/// m(x, t) u_tt - (EA u_x)_x = f(x, t) in body axes: the closure force +F_f at x = +L/2,
/// the nozzle force -F_a at x = -L/2 and the inertial relief -m(x, t) T / M(t) of the
/// rigid acceleration (5.8), gravity cancelling (5.9). K is constant; M and f change.
class AxialSystem final : public FieldSystem {
 public:
  /// `line_mass`: see FieldSystem (shared with the other field by the transient set-up).
  AxialSystem(const fem::Body& body, fem::MassScheme scheme, int quadrature_points,
              const RocketLoads& loads, bool mass_rate_term,
              std::shared_ptr<fem::LineMassSampler> line_mass = nullptr);
  void update(double t) override;
  /// The loads at the last update.
  const LoadState& loads() const { return load_; }
  /// Total mass at the last update (1^T M 1: line and point masses).
  double total_mass() const { return total_mass_; }
  /// The largest end force over [0, t_end] (sampled at 257 times), and when it occurs: the
  /// load scale of a run whose pressure may start at zero (ignition ramp, table).
  std::pair<double, double> peak_end_force(double t_end) const;
  /// The axial force P = EA u_x of each element for the displacement u (5.11).
  void element_forces(const Eigen::VectorXd& u, std::vector<double>& P) const;
  using FieldSystem::strain_energy;
  /// 1/2 u' K u from the element forces P that element_forces gave for u: the bars' sum
  /// 1/2 sum_e P_e (u_n1 - u_n0), one product per element instead of the form over K; a
  /// rigid translation drops out, so u may be the field before its rigid part is removed.
  double strain_energy(const Eigen::VectorXd& u, const std::vector<double>& P) const;
  /// The rotation rate of the body axes used by the next update (planar flight): the
  /// centrifugal load m(x, t) theta'^2 (x - x_cm) joins the end forces (docs/planar.md P.11).
  void set_rotation_rate(double theta_dot) { rate2_ = theta_dot * theta_dot; }

 private:
  const RocketLoads& loads_;
  LoadState load_;
  double total_mass_ = 0.0;
  Eigen::VectorXd f_ext_;
  double rate2_ = 0.0;                // theta'^2 of set_rotation_rate
  Eigen::VectorXd x_nodes_, f_spin_;  // node positions; the end forces plus the centrifugal load
  int aft_ = 0, fwd_ = 0;
  std::vector<double> stiffness_;  // EA / h of each element, for element_forces
  std::vector<int> n0_, n1_;       // its nodes
};

}  // namespace vmbeam::dyn
