#include "dynamics/integrators/integrator.h"

#include <cmath>
#include <sstream>
#include <string>

#include "numerics/number_text.h"
#include "numerics/parameter_error.h"
#include "dynamics/integrators/pattern_ops.h"

namespace vmbeam::dyn {

namespace {

std::string stability_message(double dt, double limit, double t, double omega_max) {
  std::ostringstream s;
  s.precision(6);
  s << "time step dt = " << dt << " exceeds the stability limit " << limit << " at t = " << t
    << " (highest frequency omega_max = " << omega_max << " rad/time)";
  return s.str();
}

}  // namespace

StabilityLimitError::StabilityLimitError(double dt, double limit, double t, double omega_max)
    : std::runtime_error(stability_message(dt, limit, t, omega_max)), dt_(dt), limit_(limit) {}

NewtonConvergenceError::NewtonConvergenceError(double t, int iterations, double residual,
                                               double tolerance)
    : std::runtime_error("Newton's iteration did not converge in the step to t = " +
                         numerics::number_text(t) + ": relative residual " +
                         numerics::number_text(residual) + " after " + std::to_string(iterations) +
                         " iterations (tolerance " + numerics::number_text(tolerance) +
                         "); reduce the time step"),
      t_(t),
      iterations_(iterations),
      residual_(residual) {}

void validate(const IntegratorOptions& options) {
  if (!(options.safety > 0.0 && options.safety <= 1.0)) {
    throw numerics::ParameterError("safety", options.safety, "must lie in (0, 1]");
  }
  if (!(options.newton.tolerance > 0.0)) {
    throw numerics::ParameterError("newton.tolerance", options.newton.tolerance, "must be positive");
  }
  if (options.newton.max_iterations < 1) {
    throw numerics::ParameterError("newton.max_iterations", options.newton.max_iterations,
                                   "must be at least 1");
  }
}

Integrator::Integrator(SecondOrderSystem& system, const IntegratorOptions& options)
    : system_(system), options_(options) {
  validate(options_);
}

double Integrator::kinetic_energy() const { return 0.5 * quadratic_form(system_.mass(), v_); }

double Integrator::strain_energy() const { return 0.5 * quadratic_form(system_.stiffness(), u_); }

void Integrator::begin_initialize(double t0, const Eigen::VectorXd& u0, const Eigen::VectorXd& v0) {
  const Eigen::Index n = system_.size();
  if (u0.size() != n || v0.size() != n) {
    throw std::invalid_argument("initialize: u0 has " + std::to_string(u0.size()) + " and v0 has " +
                                std::to_string(v0.size()) + " entries, the system has " +
                                std::to_string(n));
  }
  if (!std::isfinite(t0)) throw std::invalid_argument("initialize: t0 is not finite");
  system_.update(t0);
  require_shared_pattern(system_.mass(), system_.damping(), system_.stiffness(), n,
                         "SecondOrderSystem");
  if (system_.force().size() != n) {
    throw std::invalid_argument("SecondOrderSystem: force has " +
                                std::to_string(system_.force().size()) + " entries, size is " +
                                std::to_string(n));
  }
  t_ = t0;
  u_ = u0;
  v_ = v0;
  a_.setZero(n);
  initialized_ = true;
}

void Integrator::check_step(double t, double dt) const {
  if (!initialized_) throw std::logic_error(std::string(name()) + ": step before initialize()");
  if (t != t_) {
    std::ostringstream s;
    s.precision(17);
    s << name() << ": step from t = " << t << " but the state is at t = " << t_
      << " (the output t of one step is the input t of the next)";
    throw std::logic_error(s.str());
  }
  if (!(dt > 0.0) || !std::isfinite(dt)) {
    throw std::invalid_argument(std::string(name()) +
                                ": time step must be positive and finite, got " + numerics::number_text(dt));
  }
  const double limit = stability_limit();
  if (dt > limit) throw StabilityLimitError(dt, limit, t_, system_.highest_frequency());
}

}  // namespace vmbeam::dyn
