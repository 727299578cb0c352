// Newmark, HHT-alpha and generalized-alpha: one implicit scheme with four coefficients.
#pragma once

#include <span>
#include <string_view>
#include <vector>

#include "dynamics/integrators/effective_solver.h"
#include "dynamics/integrators/pattern_ops.h"
#include "dynamics/integrators/integrator.h"

namespace vmbeam::dyn {

/// The four coefficients in the convention of Chung & Hulbert (1993): the balance of a constant
/// system is taken with weight 1 - alpha_m on the new inertia and 1 - alpha_f on the new
/// internal and external forces; beta, gamma are Newmark's (1959).
struct AlphaCoefficients {
  double alpha_m = 0.0;
  double alpha_f = 0.0;
  double beta = 0.25;
  double gamma = 0.5;

  /// Newmark (1959): alpha_m = alpha_f = 0. Default: average acceleration (trapezoidal rule),
  /// unconditionally stable, no numerical damping. 2 beta < gamma is conditionally stable.
  static AlphaCoefficients newmark(double beta = 0.25, double gamma = 0.5);

  /// Hilber, Hughes & Taylor (1977) with their alpha in [-1/3, 0]: HHT's balance
  /// M a_{n+1} + (1 + alpha) K u_{n+1} - alpha K u_n = f(t_{n+1+alpha}) is alpha_m = 0,
  /// alpha_f = -alpha here; gamma = 1/2 - alpha, beta = (1 - alpha)^2 / 4;
  /// rho_inf = (1 + alpha) / (1 - alpha).
  static AlphaCoefficients hht(double alpha);

  /// Chung & Hulbert (1993) optimal set for a high-frequency spectral radius rho_inf in
  /// [0, 1]: alpha_m = (2 rho_inf - 1)/(rho_inf + 1), alpha_f = rho_inf/(rho_inf + 1),
  /// gamma = 1/2 - alpha_m + alpha_f, beta = (1 - alpha_m + alpha_f)^2 / 4.
  static AlphaCoefficients generalized_alpha(double rho_inf);
};

/// Throws numerics::ParameterError unless the set is Newmark with gamma >= 1/2, beta >= 0
/// (conditionally stable when 2 beta < gamma) or an unconditionally stable alpha set.
void validate(const AlphaCoefficients& coefficients);

/// The generalized-alpha family for time-dependent M(t), C(t), K(t), f(t).
///
/// Form (Arnold & Bruls 2007, "Convergence of the generalized-alpha scheme for constrained
/// mechanical systems", Multibody Syst. Dyn. 18:185-202): the equation of motion holds at
/// t_{n+1} with the matrices there, M_{n+1} a_{n+1} + C_{n+1} v_{n+1} + K_{n+1} u_{n+1} = f_{n+1};
/// Newmark's update uses an algorithmic acceleration b with
/// (1 - alpha_m) b_{n+1} + alpha_m b_n = (1 - alpha_f) a_{n+1} + alpha_f a_n.
/// For constant matrices this is Chung & Hulbert's scheme exactly (same spectrum, same b); when
/// M varies it stays second order, whereas weighting M_n a_n and M_{n+1} a_{n+1} with
/// alpha_m != alpha_f leaves an O(dt) residual, about (alpha_f - alpha_m) dt M' a (see
/// docs/integrators.md and the Bessel test).
class GeneralizedAlpha final : public Integrator {
 public:
  /// Validates the coefficients (unconditionally stable sets, or Newmark with any
  /// gamma >= 1/2, beta >= 0) and keeps a reference to the system.
  GeneralizedAlpha(SecondOrderSystem& system, const AlphaCoefficients& coefficients,
                   const IntegratorOptions& options = {});

  /// "newmark" (alpha_m = alpha_f = 0), "hht" (alpha_m = 0) or "generalized-alpha".
  std::string_view name() const override { return name_; }
  /// Updates the system at t0, analyses the shared pattern once, solves for a_0; b_0 = a_0.
  void initialize(double t0, const Eigen::VectorXd& u0, const Eigen::VectorXd& v0) override;
  /// One step: Newmark predictors, update(t + dt), one solve with
  /// S = M + gamma' dt C + beta' dt^2 K (gamma', beta' = gamma, beta times
  /// (1 - alpha_f)/(1 - alpha_m)), correctors. A StateDependentSystem is solved for a_{n+1}
  /// by Newton's method on r(a) = f - M a - g(u* + beta' dt^2 a, v* + gamma' dt a) with the
  /// tangent S above (Hughes 2000, Sec. 9.3.2 for Newmark; Chung & Hulbert 1993, Sec. 4),
  /// to options().newton; a step that does not converge throws NewtonConvergenceError.
  void step(double& t, double dt) override;
  /// +infinity, or Omega_crit / omega_max for a conditionally stable Newmark (2 beta < gamma).
  double stability_limit() const override;
  /// Work counters of the effective-matrix solver.
  SolverStats solver_stats() const override;

  /// The coefficients in force.
  const AlphaCoefficients& coefficients() const { return c_; }
  /// The algorithmic acceleration b_n that Newmark's update uses (equals a() for Newmark).
  const Eigen::VectorXd& algorithmic_acceleration() const { return plain_ ? a_ : b_; }
  /// The relative residuals (NewtonOptions::tolerance's measure) of the last step's Newton
  /// iterates, the first at the initial guess a_n; empty for a linear system.
  std::span<const double> newton_residuals() const { return {residuals_.data(), residual_count_}; }

 private:
  void newton_solve(double t_new, double c_c, double c_k);

  std::vector<double> residuals_;    // sized once: max_iterations + 1
  std::size_t residual_count_ = 0;
  long newton_iterations_ = 0;
  Eigen::VectorXd u_star_, v_star_, dx_;
  AlphaCoefficients c_;
  std::string_view name_;
  double omega_crit_;  // critical omega*dt; +infinity if unconditionally stable
  EffectiveSolver solver_;
  StateDependentSystem* nonlinear_;  // the system, if its matrices depend on the state
  bool symmetric_ = true;  // the system declares M, C, K symmetric (read at initialize)
  // Newmark's own members on a linear system: b = a and w = 0, so b_ and w_ are not kept.
  bool plain_ = false;
  ContiguousColumns columns_;  // the shared pattern's column runs (read at initialize)
  Eigen::VectorXd b_, w_, rhs_, x_;
};

}  // namespace vmbeam::dyn
