#include "dynamics/integrators/central_difference.h"

#include <cmath>
#include <limits>
#include <string>

#include "dynamics/integrators/pattern_ops.h"

namespace vmbeam::dyn {

namespace {

// One pass over the shared pattern: y -= K u + C v, d = diag(M + c_c C), and whether M or C has
// a nonzero off-diagonal value. Fused because the lumped step is memory-bound.
bool residual_and_diagonal(const SparseMatrix& M, const SparseMatrix& C, const SparseMatrix& K,
                           double c_c, const Eigen::VectorXd& u, const Eigen::VectorXd& v,
                           Eigen::VectorXd& y, Eigen::VectorXd& d) {
  const int* outer = K.outerIndexPtr();
  const int* inner = K.innerIndexPtr();
  const double* m = M.valuePtr();
  const double* c = C.valuePtr();
  const double* k = K.valuePtr();
  bool off_diagonal = false;
  d.setZero();
  for (Eigen::Index j = 0; j < K.cols(); ++j) {
    const double uj = u[j];
    const double vj = v[j];
    for (int p = outer[j]; p < outer[j + 1]; ++p) {
      const int i = inner[p];
      y[i] -= k[p] * uj + c[p] * vj;
      if (i == j) {
        d[j] = m[p] + c_c * c[p];
      } else if (m[p] != 0.0 || c[p] != 0.0) {
        off_diagonal = true;
      }
    }
  }
  return !off_diagonal;
}

}  // namespace

CentralDifference::CentralDifference(SecondOrderSystem& system, const IntegratorOptions& options)
    : Integrator(system, options) {
  // The explicit step uses C and K as given; a state-dependent g(u, v) needs its own scheme.
  if (dynamic_cast<const StateDependentSystem*>(&system) != nullptr) {
    throw std::invalid_argument(
        "central-difference: a state-dependent system (StateDependentSystem) needs an implicit "
        "scheme, which solves each step by Newton's method");
  }
}

CentralDifference::~CentralDifference() = default;

double CentralDifference::stability_limit() const {
  const double omega_max = system_.highest_frequency();
  if (!(omega_max > 0.0)) return std::numeric_limits<double>::infinity();
  return 2.0 / omega_max;
}

SolverStats CentralDifference::solver_stats() const {
  return solver_ ? solver_->stats() : SolverStats{};
}

void CentralDifference::solve_acceleration(double c_c) {
  const SparseMatrix& M = system_.mass();
  const SparseMatrix& C = system_.damping();
  const SparseMatrix& K = system_.stiffness();
  // x_ holds diag(M + c_c C) on return from the fused pass; rhs_ already holds f.
  lumped_ = residual_and_diagonal(M, C, K, c_c, u_, v_, rhs_, x_);
  if (lumped_) {
    for (Eigen::Index i = 0; i < x_.size(); ++i) {
      if (!(x_[i] > 0.0)) {
        throw LinearSolveError(
            "central-difference: lumped mass + dt/2 damping is not positive at unknown " +
            std::to_string(i));
      }
    }
    x_ = rhs_.cwiseQuotient(x_);
    return;
  }
  if (!solver_) {
    // Created once, at the first consistent (non-diagonal) mass.
    solver_ = std::make_unique<EffectiveSolver>(options_.solver);
    solver_->analyze(M, system_.symmetric());
  }
  solver_->set_matrix(1.0, M, c_c, C, 0.0, K);
  solver_->solve(rhs_, x_);
}

void CentralDifference::initialize(double t0, const Eigen::VectorXd& u0,
                                   const Eigen::VectorXd& v0) {
  begin_initialize(t0, u0, v0);
  const Eigen::Index n = system_.size();
  rhs_.setZero(n);
  x_.setZero(n);
  // M_0 a_0 = f_0 - C_0 v_0 - K_0 u_0.
  rhs_ = system_.force();
  solve_acceleration(0.0);
  a_.swap(x_);
}

void CentralDifference::step(double& t, double dt) {
  check_step(t, dt);
  const double half = 0.5 * dt;
  v_ += half * a_;  // v_{n+1/2}
  u_ += dt * v_;
  const double t_new = t_ + dt;
  system_.update(t_new);
  rhs_ = system_.force();
  // (M + dt/2 C) a_{n+1} = f - K u_{n+1} - C v_{n+1/2}.
  solve_acceleration(half);
  a_.swap(x_);
  v_ += half * a_;
  t_ = t_new;
  t = t_;
}

}  // namespace vmbeam::dyn
