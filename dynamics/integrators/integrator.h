// The common interface of the time integrators over a SecondOrderSystem, and their errors.
#pragma once

#include <stdexcept>
#include <string_view>

#include "dynamics/integrators/effective_solver.h"
#include "dynamics/integrators/second_order_system.h"

namespace vmbeam::dyn {

/// A time step above the stability limit of a conditionally stable scheme.
class StabilityLimitError : public std::runtime_error {
 public:
  /// The message names dt, the limit, the time and omega_max.
  StabilityLimitError(double dt, double limit, double t, double omega_max);
  /// The rejected step.
  double dt() const { return dt_; }
  /// The stability limit at the time of the step.
  double limit() const { return limit_; }

 private:
  double dt_;
  double limit_;
};

/// A Newton iteration of an implicit step on a StateDependentSystem did not converge.
class NewtonConvergenceError : public std::runtime_error {
 public:
  /// The message names the time of the step, the iterations and the residual reached.
  NewtonConvergenceError(double t, int iterations, double residual, double tolerance);
  /// The time t_{n+1} the step was to reach.
  double time() const { return t_; }
  /// Newton iterations taken (the limit).
  int iterations() const { return iterations_; }
  /// The relative residual of the last iterate (see NewtonOptions::tolerance).
  double residual() const { return residual_; }

 private:
  double t_;
  int iterations_;
  double residual_;
};

/// Newton's method inside an implicit step of a StateDependentSystem (linear systems take
/// one solve and ignore these).
struct NewtonOptions {
  /// Converged when ||f - M a - g(u, v)||_2 <= tolerance (||f||_2 + ||M a||_2 + ||g||_2): the
  /// residual of the equation of motion relative to the size of its terms.
  double tolerance = 1e-10;
  /// Corrections allowed per step; more throw NewtonConvergenceError naming the time.
  int max_iterations = 20;
};

/// Options shared by all schemes.
struct IntegratorOptions {
  /// The linear solves with the effective matrix.
  SolverOptions solver{};
  /// Newton's iteration for state-dependent systems (implicit schemes).
  NewtonOptions newton{};
  /// stable_step() = safety * stability_limit(); a margin for the growth of the highest
  /// frequency within a step as the mass burns away.
  double safety = 0.9;
};

/// Throws numerics::ParameterError naming "safety" unless it lies in (0, 1], "newton.tolerance"
/// unless it is positive, "newton.max_iterations" unless it is at least 1.
void validate(const IntegratorOptions& options);

/// A one-step method for M(t) a + C(t) v + K(t) u = f(t). It owns the state (t, u, v, a) and
/// calls system.update() itself; the caller chooses the steps.
class Integrator {
 public:
  virtual ~Integrator() = default;
  Integrator(const Integrator&) = delete;
  Integrator& operator=(const Integrator&) = delete;

  /// The scheme's name as the factory knows it ("newmark", "central-difference", ...).
  virtual std::string_view name() const = 0;

  /// Sets the state at t0: updates the system at t0 and solves
  /// M_0 a_0 = f_0 - C_0 v_0 - K_0 u_0 for the initial acceleration.
  virtual void initialize(double t0, const Eigen::VectorXd& u0, const Eigen::VectorXd& v0) = 0;

  /// Advances the state from t to t + dt and sets t = t + dt: the output t of one call is the
  /// input t of the next (a t other than time() is a logic_error). dt may change every call.
  /// Throws StabilityLimitError if dt exceeds stability_limit().
  virtual void step(double& t, double dt) = 0;

  /// The largest step the scheme accepts at the current state (+infinity if unconditionally
  /// stable), from the system's highest_frequency() at the last update.
  virtual double stability_limit() const = 0;

  /// Work counters of the linear solver (all zero if the scheme solves none).
  virtual SolverStats solver_stats() const = 0;

  /// safety * stability_limit(): the automatic step of an explicit scheme.
  double stable_step() const { return options_.safety * stability_limit(); }

  /// Time of the current state.
  double time() const { return t_; }
  /// Displacements at time().
  const Eigen::VectorXd& u() const { return u_; }
  /// Velocities at time().
  const Eigen::VectorXd& v() const { return v_; }
  /// Accelerations at time(), satisfying M a = f - C v - K u there.
  const Eigen::VectorXd& a() const { return a_; }

  /// 1/2 v' M v with the mass at time().
  double kinetic_energy() const;
  /// 1/2 u' K u with the stiffness at time().
  double strain_energy() const;

  /// The system being advanced.
  const SecondOrderSystem& system() const { return system_; }
  /// The options in force.
  const IntegratorOptions& options() const { return options_; }

 protected:
  Integrator(SecondOrderSystem& system, const IntegratorOptions& options);

  /// Sizes the state, updates the system at t0 and checks the shared pattern.
  void begin_initialize(double t0, const Eigen::VectorXd& u0, const Eigen::VectorXd& v0);
  /// Enforces the step contract (initialized, t == time(), dt positive and within the limit).
  void check_step(double t, double dt) const;

  SecondOrderSystem& system_;
  IntegratorOptions options_;
  double t_ = 0.0;
  bool initialized_ = false;
  Eigen::VectorXd u_, v_, a_;
};

}  // namespace vmbeam::dyn
