#include "dynamics/integrators/linear_solver.h"

#include <algorithm>

#include "numerics/banded_factor.h"
#include "numerics/cholmod_factor.h"
#include "numerics/klu_factor.h"

namespace vmbeam::dyn {

std::string_view backend_name(SolverBackend backend) {
  switch (backend) {
    case SolverBackend::automatic: return "automatic";
    case SolverBackend::cholmod: return "cholmod";
    case SolverBackend::tridiagonal: return "tridiagonal";
    case SolverBackend::banded_cholesky: return "banded-cholesky";
    case SolverBackend::banded_lu: return "banded-lu";
    case SolverBackend::klu: return "klu";
  }
  return "?";
}

bool symmetric_backend(SolverBackend backend) {
  return backend == SolverBackend::cholmod || backend == SolverBackend::tridiagonal ||
         backend == SolverBackend::banded_cholesky;
}

SolverBackend choose_backend(const SparseMatrix& pattern, bool symmetric) {
  const numerics::Band band = numerics::band_of(pattern);
  const double n = static_cast<double>(pattern.rows());
  const int kd = std::max(band.lower, band.upper);
  if (symmetric) {
    if (kd <= 1) return SolverBackend::tridiagonal;
    return (2.0 * kd + 1.0) * n <= 2.0 * static_cast<double>(pattern.nonZeros())
               ? SolverBackend::banded_cholesky
               : SolverBackend::cholmod;
  }
  return (band.lower + band.upper + 1.0) * n <= 2.0 * static_cast<double>(pattern.nonZeros())
             ? SolverBackend::banded_lu
             : SolverBackend::klu;
}

FactorizationError::FactorizationError(SolverBackend backend, Eigen::Index pivot,
                                       const std::string& context)
    : LinearSolveError(std::string(backend_name(backend)) + " factorization failed" +
                       (pivot >= 0 ? " at pivot " + std::to_string(pivot) : std::string()) +
                       (symmetric_backend(backend) ? " (not positive definite)" : " (singular)") +
                       (context.empty() ? std::string() : ": " + context)),
      backend_(backend),
      pivot_(pivot) {}

namespace {

class CholmodSolver final : public LinearSolver {
 public:
  SolverBackend backend() const override { return SolverBackend::cholmod; }
  void analyze(const SparseMatrix& pattern) override { factor_.analyze_full(pattern); }
  FactorStatus factorize(const SparseMatrix& A) override {
    factor_.factorize_full(A);
    if (factor_.ok()) return {};
    const Eigen::Index pivot = factor_.failed_pivot();
    return {pivot >= 0 ? pivot : 0};
  }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override { factor_.solve_into(b, x); }
  bool cheap_refactorization() const override { return !factor_.supernodal(); }

 private:
  numerics::CholmodFactor factor_;
};

class BandedSolver final : public LinearSolver {
 public:
  explicit BandedSolver(SolverBackend backend) : backend_(backend) {}
  SolverBackend backend() const override { return backend_; }
  void analyze(const SparseMatrix& pattern) override {
    using Kind = numerics::BandedFactor::Kind;
    factor_.analyze(pattern, backend_ == SolverBackend::tridiagonal       ? Kind::tridiagonal
                             : backend_ == SolverBackend::banded_cholesky ? Kind::cholesky
                                                                          : Kind::lu);
  }
  FactorStatus factorize(const SparseMatrix& A) override {
    const int info = factor_.factorize(A);
    return {info > 0 ? Eigen::Index(info - 1) : Eigen::Index(-1)};
  }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override { factor_.solve(b, x); }

 private:
  SolverBackend backend_;
  numerics::BandedFactor factor_;
};

class KluSolver final : public LinearSolver {
 public:
  SolverBackend backend() const override { return SolverBackend::klu; }
  void analyze(const SparseMatrix& pattern) override { factor_.analyze(pattern); }
  FactorStatus factorize(const SparseMatrix& A) override {
    const int k = factor_.factorize(A);
    return {k > 0 ? Eigen::Index(k - 1) : Eigen::Index(-1)};
  }
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) override { factor_.solve(b, x); }

 private:
  numerics::KluFactor factor_;
};

}  // namespace

std::unique_ptr<LinearSolver> make_linear_solver(SolverBackend backend) {
  switch (backend) {
    case SolverBackend::cholmod: return std::make_unique<CholmodSolver>();
    case SolverBackend::tridiagonal:
    case SolverBackend::banded_cholesky:
    case SolverBackend::banded_lu: return std::make_unique<BandedSolver>(backend);
    case SolverBackend::klu: return std::make_unique<KluSolver>();
    case SolverBackend::automatic: break;
  }
  throw std::invalid_argument("make_linear_solver: choose a backend first (choose_backend())");
}

}  // namespace vmbeam::dyn
