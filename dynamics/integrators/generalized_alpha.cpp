#include "dynamics/integrators/generalized_alpha.h"

#include <cmath>
#include <limits>
#include <string>

#include "numerics/number_text.h"
#include "numerics/parameter_error.h"
#include "dynamics/integrators/pattern_ops.h"

namespace vmbeam::dyn {

AlphaCoefficients AlphaCoefficients::newmark(double beta, double gamma) {
  return AlphaCoefficients{0.0, 0.0, beta, gamma};
}

AlphaCoefficients AlphaCoefficients::hht(double alpha) {
  if (!(alpha >= -1.0 / 3.0 && alpha <= 0.0)) {
    throw numerics::ParameterError("alpha", alpha,
                                   "must lie in [-1/3, 0] (Hilber-Hughes-Taylor 1977 sign)");
  }
  return AlphaCoefficients{0.0, -alpha, 0.25 * (1.0 - alpha) * (1.0 - alpha), 0.5 - alpha};
}

AlphaCoefficients AlphaCoefficients::generalized_alpha(double rho_inf) {
  if (!(rho_inf >= 0.0 && rho_inf <= 1.0)) {
    throw numerics::ParameterError("rho_inf", rho_inf, "must lie in [0, 1] (Chung-Hulbert 1993)");
  }
  // Chung & Hulbert (1993): second order, unconditionally stable, maximal
  // high-frequency dissipation for the given rho_inf, minimal low-frequency dissipation.
  const double alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
  const double alpha_f = rho_inf / (rho_inf + 1.0);
  const double g = 0.5 - alpha_m + alpha_f;
  return AlphaCoefficients{alpha_m, alpha_f, 0.25 * (g + 0.5) * (g + 0.5), g};
}

void validate(const AlphaCoefficients& c) {
  if (c.alpha_m == 0.0 && c.alpha_f == 0.0) {
    // Newmark (1959); Hughes, The Finite Element Method (2000), Sec. 9.1: gamma < 1/2 grows
    // (negative numerical damping); 2 beta >= gamma >= 1/2 is unconditionally stable, and
    // 0 <= 2 beta < gamma conditionally stable (beta = 0: the explicit member).
    if (!(c.gamma >= 0.5)) {
      throw numerics::ParameterError("gamma", c.gamma, "must be at least 1/2 (gamma < 1/2 grows without bound)");
    }
    if (!(c.beta >= 0.0) || !std::isfinite(c.beta)) {
      throw numerics::ParameterError("beta", c.beta, "must be a finite number >= 0");
    }
    return;
  }
  // Chung & Hulbert (1993): the unconditional-stability conditions of the alpha family.
  if (!(c.alpha_m < 1.0 && c.alpha_m <= c.alpha_f && c.alpha_f <= 0.5 &&
        c.beta >= 0.25 + 0.5 * (c.alpha_f - c.alpha_m) && c.gamma >= 0.5)) {
    throw numerics::ParameterError(
        "alpha_f", c.alpha_f,
        "the generalized-alpha set must satisfy alpha_m <= alpha_f <= 1/2 and beta >= 1/4 + "
        "(alpha_f - alpha_m)/2 (alpha_m = " + numerics::number_text(c.alpha_m) + ", beta = " +
            numerics::number_text(c.beta) + ", gamma = " + numerics::number_text(c.gamma) + ")");
  }
}

GeneralizedAlpha::GeneralizedAlpha(SecondOrderSystem& system, const AlphaCoefficients& c,
                                   const IntegratorOptions& options)
    : Integrator(system, options),
      c_(c),
      solver_(options.solver),
      nonlinear_(dynamic_cast<StateDependentSystem*>(&system)) {
  validate(c);
  if (nonlinear_ != nullptr) residuals_.assign(static_cast<std::size_t>(options_.newton.max_iterations) + 1, 0.0);
  const bool newmark = c.alpha_m == 0.0 && c.alpha_f == 0.0;
  plain_ = newmark && nonlinear_ == nullptr;
  if (newmark) {
    // Hughes, The Finite Element Method (2000), Ch. 9 (Newmark stability): undamped critical Omega
    // = omega dt for 2 beta < gamma; damping only raises it, so the undamped value is a safe bound.
    const double d = 0.5 * c.gamma - c.beta;
    omega_crit_ = d > 0.0 ? 1.0 / std::sqrt(d) : std::numeric_limits<double>::infinity();
    name_ = "newmark";
  } else {
    omega_crit_ = std::numeric_limits<double>::infinity();
    name_ = c.alpha_m == 0.0 ? "hht" : "generalized-alpha";
  }
}

SolverStats GeneralizedAlpha::solver_stats() const {
  SolverStats s = solver_.stats();
  s.newton_iterations = newton_iterations_;
  return s;
}

double GeneralizedAlpha::stability_limit() const {
  if (std::isinf(omega_crit_)) return omega_crit_;
  return omega_crit_ / system_.highest_frequency();
}

void GeneralizedAlpha::initialize(double t0, const Eigen::VectorXd& u0, const Eigen::VectorXd& v0) {
  begin_initialize(t0, u0, v0);
  const Eigen::Index n = system_.size();
  b_.setZero(n);
  w_.setZero(n);
  rhs_.setZero(n);
  x_.setZero(n);
  const SparseMatrix& M = system_.mass();
  symmetric_ = system_.symmetric();
  columns_ = ContiguousColumns(M);
  solver_.analyze(M, symmetric_);
  // M_0 a_0 = f_0 - C_0 v_0 - K_0 u_0 (f_0 - g(u_0, v_0) for a state-dependent system): M is
  // positive definite even for a free-free body.
  rhs_ = system_.force();
  if (nonlinear_ != nullptr) {
    u_star_.setZero(n);
    v_star_.setZero(n);
    dx_.setZero(n);
    nonlinear_->update(t0, u_, v_);
    rhs_ = system_.force() - nonlinear_->internal_force();
  } else {
    subtract_products(system_.damping(), v_, system_.stiffness(), u_, rhs_);
  }
  solver_.set_matrix(1.0, M, 0.0, system_.damping(), 0.0, system_.stiffness());
  solver_.solve(rhs_, a_);
  // b_0 = a_0: b then lags a by (alpha_m - alpha_f) dt, an O(dt) start-up difference that
  // decays geometrically and leaves u, v second order (Arnold & Bruls 2007).
  b_ = a_;
}

void GeneralizedAlpha::step(double& t, double dt) {
  check_step(t, dt);
  const double am = c_.alpha_m;
  const double af = c_.alpha_f;
  const double beta = c_.beta;
  const double gamma = c_.gamma;
  // b_{n+1} = c1 a_{n+1} + w with w = (alpha_f a_n - alpha_m b_n)/(1 - alpha_m).
  const double c1 = (1.0 - af) / (1.0 - am);
  // Newmark's own members (alpha_m = alpha_f = 0) have b = a and w = 0: their passes over w
  // are skipped (the same values: the terms skipped are exact zeros), and both predictors
  // are taken in one pass over u, v and a (the same expressions, so the same doubles: at
  // 1e5 elements the vectors no longer stay in cache, and each pass is a trip to memory).
  const Eigen::Index n = u_.size();
  if (plain_) {
    double* __restrict u = u_.data();
    double* __restrict v = v_.data();
    const double* __restrict a = a_.data();
    const double du = dt * dt, hu = 0.5 - beta, hv = 1.0 - gamma;
    for (Eigen::Index i = 0; i < n; ++i) {
      u[i] += dt * v[i] + du * (hu * a[i]);
      v[i] += dt * (hv * a[i]);
    }
  } else {
    w_ = (af * a_ - am * b_) / (1.0 - am);
    // Newmark (1959) predictors: everything but the c1 a_{n+1} part of b_{n+1}.
    u_ += dt * v_ + (dt * dt) * ((0.5 - beta) * b_ + beta * w_);
    v_ += dt * ((1.0 - gamma) * b_ + gamma * w_);
  }
  const double t_new = t_ + dt;
  const double c_c = gamma * dt * c1;
  const double c_k = beta * dt * dt * c1;
  if (nonlinear_ != nullptr) {
    newton_solve(t_new, c_c, c_k);
    b_ = c1 * x_ + w_;
    a_.swap(x_);
    t_ = t_new;
    t = t_;
    return;
  }
  system_.update(t_new);
  // M a + C (v* + c_c a) + K (u* + c_k a) = f at t_{n+1}.
  // An undamped system (has_damping() false) skips the zero values of C.
  const bool damped = system_.has_damping();
  const SecondOrderSystem::ScaledMatrix M = system_.scaled_mass();
  if (symmetric_ && !damped) {
    // Rows as columns: one dot product per row instead of a chain of updates of each y_i,
    // with f read in the same pass (and S formed in it, for a large S).
    solver_.set_matrix_with_residual(M.scale, *M.matrix, system_.damping(), c_k, system_.stiffness(),
                                     columns_, system_.force(), u_, rhs_);
  } else {
    rhs_ = system_.force();
    if (symmetric_) subtract_symmetric_products(system_.damping(), v_, system_.stiffness(), u_, rhs_);
    else if (damped) subtract_products(system_.damping(), v_, system_.stiffness(), u_, rhs_);
    else subtract_product(system_.stiffness(), u_, rhs_);
    solver_.set_matrix(M.scale, *M.matrix, damped ? c_c : 0.0, system_.damping(), c_k, system_.stiffness());
  }
  solver_.solve(rhs_, x_);
  if (plain_) {
    // Both correctors in one pass; b = a needs no copy (algorithmic_acceleration() gives a).
    double* __restrict u = u_.data();
    double* __restrict v = v_.data();
    const double* __restrict x = x_.data();
    for (Eigen::Index i = 0; i < n; ++i) {
      u[i] += c_k * x[i];
      v[i] += c_c * x[i];
    }
  } else {
    u_ += c_k * x_;
    v_ += c_c * x_;
    b_ = c1 * x_ + w_;
  }
  a_.swap(x_);
  t_ = t_new;
  t = t_;
}

// Newton's method for a_{n+1} = x: u = u* + c_k x, v = v* + c_c x, r(x) = f - M x - g(u, v),
// dr/dx = -(M + c_c C_T + c_k K_T) = -S (M taken as state-independent, as the interface
// states), so each correction solves S dx = r. Quadratic near the solution for a smooth g
// (Dennis & Schnabel 1996, Thm. 5.2.1). On return u_, v_ hold the converged state.
void GeneralizedAlpha::newton_solve(double t_new, double c_c, double c_k) {
  u_star_ = u_;
  v_star_ = v_;
  x_ = a_;  // the initial guess: the acceleration does not jump
  residual_count_ = 0;
  const NewtonOptions& opt = options_.newton;
  for (int it = 0;; ++it) {
    u_ = u_star_ + c_k * x_;
    v_ = v_star_ + c_c * x_;
    nonlinear_->update(t_new, u_, v_);
    const SparseMatrix& M = system_.mass();
    multiply(M, x_, dx_);  // dx_ holds M x for the moment
    const Eigen::VectorXd& f = system_.force();
    const Eigen::VectorXd& g = nonlinear_->internal_force();
    const double scale = f.norm() + dx_.norm() + g.norm();
    rhs_ = f - dx_ - g;
    const double r = rhs_.norm();
    const double relative = scale > 0.0 ? r / scale : 0.0;
    residuals_[residual_count_++] = relative;
    if (relative <= opt.tolerance) return;
    if (it == opt.max_iterations || !std::isfinite(relative)) {
      throw NewtonConvergenceError(t_new, it, relative, opt.tolerance);
    }
    solver_.set_matrix(1.0, M, c_c, system_.damping(), c_k, system_.stiffness());
    solver_.solve(rhs_, dx_);
    x_ += dx_;
    ++newton_iterations_;
  }
}

}  // namespace vmbeam::dyn
