#include "fem/square_root_shift_invert.h"

#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>

#include "numerics/number_text.h"
#include "numerics/parameter_error.h"

namespace vmbeam::fem {

ShiftError::ShiftError(double sigma, double ratio, const std::string& reason)
    : std::runtime_error("shift-invert at sigma = " + numerics::number_text(sigma) + ": " + reason),
      sigma_(sigma),
      ratio_(ratio) {}

SquareRootShiftInvert::SquareRootShiftInvert(const SquareRootPencil& pencil, double max_ratio)
    : pencil_(pencil), n_(pencil.size()), max_ratio_(max_ratio), qr_(pencil.size(), pencil.bandwidth()) {
  // nu >= 1 is an indefinite H = R^T R - C^T C, whatever bound is asked for; the Lanczos
  // estimate of nu is a Ritz value, a lower bound converged to 1e-6, so a bound near 1 could
  // let an indefinite H through.
  if (!(max_ratio > 0.0 && max_ratio <= 0.99)) {
    throw numerics::ParameterError("max_ratio", max_ratio,
                                   "must lie in (0, 0.99]: a compressive share nu >= 1 makes K + K_G - "
                                   "sigma M indefinite");
  }
}

namespace {

// z -> R^{-T} C^T C R^{-1} z: symmetric, with the eigenvalues of the pencil (C^T C, R^T R).
class RatioOp {
 public:
  using Scalar = double;
  RatioOp(const SquareRootPencil& pencil, const BandedQR& qr) : pencil_(pencil), qr_(qr), t_(qr.size()), u_(qr.size()) {}
  Eigen::Index rows() const { return qr_.size(); }
  Eigen::Index cols() const { return qr_.size(); }
  void perform_op(const double* x_in, double* y_out) const {
    t_ = Eigen::Map<const Eigen::VectorXd>(x_in, rows());
    qr_.solve_triangular(t_);
    u_.setZero();
    pencil_.add_product(RowKind::compression, 1.0, t_, u_);
    qr_.solve_transposed(u_);
    Eigen::Map<Eigen::VectorXd>(y_out, rows()) = u_;
  }

 private:
  const SquareRootPencil& pencil_;
  const BandedQR& qr_;
  mutable Eigen::VectorXd t_, u_;
};

}  // namespace

void SquareRootShiftInvert::set_shift(double sigma) {
  if (factored_ && sigma == sigma_) return;
  factored_ = false;
  sigma_ = sigma;
  pencil_.factor(sigma, qr_);
  // The mass rows alone have full rank, so R is regular unless M is singular.
  if (!(qr_.diagonal_ratio() > 0.0)) throw ShiftError(sigma, 0.0, "the factor is singular (zero mass?)");
  nu_ = 0.0;
  if (pencil_.has_compression()) {
    estimate_ratio();
    if (!(nu_ < 1.0)) {
      throw ShiftError(sigma, nu_, "K + K_G - sigma M is indefinite: the compressive axial force takes " +
                                       numerics::number_text(nu_) + " (>= 1) of the stiffness");
    }
    if (!(nu_ <= max_ratio_)) {
      throw ShiftError(sigma, nu_, "the compressive axial force takes " + numerics::number_text(nu_) +
                                       " of the stiffness (at most " + numerics::number_text(max_ratio_) + ")");
    }
  }
  factored_ = true;
}

void SquareRootShiftInvert::estimate_ratio() {
  RatioOp op(pencil_, qr_);
  const int ncv = std::min(n_, 20);
  if (n_ < 3) {
    // Too small for Lanczos: the dense pencil.
    Eigen::MatrixXd D(n_, n_);
    Eigen::VectorXd e(n_), y(n_);
    for (int j = 0; j < n_; ++j) {
      e.setZero();
      e[j] = 1.0;
      op.perform_op(e.data(), y.data());
      D.col(j) = y;
    }
    nu_ = Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(0.5 * (D + D.transpose())).eigenvalues().maxCoeff();
    return;
  }
  Spectra::SymEigsSolver<RatioOp> eigs(op, 1, ncv);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestAlge, 1000, 1e-6);
  if (eigs.info() != Spectra::CompInfo::Successful) {
    throw ShiftError(sigma_, 1.0, "the ratio of compressive to total stiffness did not converge");
  }
  nu_ = eigs.eigenvalues()(0);
}

void SquareRootShiftInvert::perform_op(const double* x_in, double* y_out) {
  b_ = Eigen::Map<const Eigen::VectorXd>(x_in, n_);
  solve(b_, x_);
  Eigen::Map<Eigen::VectorXd>(y_out, n_) = x_;
}

void SquareRootShiftInvert::solve(const Eigen::VectorXd& b, Eigen::VectorXd& x) {
  if (!factored_) throw std::logic_error("shift-invert: set_shift first");
  x = b;
  qr_.solve(x);
  if (!pencil_.has_compression()) return;
  // PCG on H x = b, H = R^T R - C^T C, preconditioner (R^T R)^{-1}; x0 = (R^T R)^{-1} b.
  Eigen::VectorXd Hp(n_);
  auto apply_H = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
    qr_.multiply(v, out, scratch_);
    pencil_.add_product(RowKind::compression, -1.0, v, out);
  };
  apply_H(x, Hp);
  r_ = b - Hp;
  z_ = r_;
  qr_.solve(z_);
  const double b_norm = std::sqrt(std::max(b.dot(x), 0.0));  // ||b|| in the preconditioner's norm
  double rz = r_.dot(z_);
  p_ = z_;
  // With nu <= 1/2 the condition number is at most 2: 25 iterations reduce the error by
  // 0.18^25 ~ 1e-19 (4 to 6 are taken on the paper deck, the spectrum of the preconditioned
  // operator clustering at 1); more mean a stall at round-off.
  constexpr int max_iterations = 60;
  constexpr double tolerance = 1e-15;
  int it = 0;
  for (; it < max_iterations && std::sqrt(std::max(rz, 0.0)) > tolerance * b_norm; ++it) {
    apply_H(p_, Hp);
    const double pHp = p_.dot(Hp);
    if (!(pHp > 0.0)) throw ShiftError(sigma_, 1.0, "K + K_G - sigma M is not positive definite (p' H p <= 0)");
    const double alpha = rz / pHp;
    x += alpha * p_;
    r_ -= alpha * Hp;
    z_ = r_;
    qr_.solve(z_);
    const double rz_new = r_.dot(z_);
    p_ = z_ + (rz_new / rz) * p_;
    rz = rz_new;
  }
  pcg_iterations_ += it;
  if (!(std::sqrt(std::max(rz, 0.0)) <= 1e-12 * b_norm)) {
    throw ShiftError(sigma_, nu_, "conjugate gradients stalled at a relative residual of " +
                                      numerics::number_text(std::sqrt(std::max(rz, 0.0)) / b_norm));
  }
}

}  // namespace vmbeam::fem
