// Spectra operator y = (K + K_G - sigma M)^{-1} x from a banded QR of the square-root form.
#pragma once

#include <Eigen/Dense>
#include <stdexcept>
#include <string>

#include "fem/banded_qr.h"
#include "fem/square_root_pencil.h"

namespace vmbeam::fem {

/// K + K_G - sigma M is not, or not safely, positive definite at this shift: the caller
/// lowers the shift. `ratio` is the largest eigenvalue of the compressive geometric
/// stiffness against the rest, C^T C against K + T^T T - sigma M (>= 1: indefinite).
class ShiftError : public std::runtime_error {
 public:
  ShiftError(double sigma, double ratio, const std::string& reason);
  double sigma() const { return sigma_; }
  double ratio() const { return ratio_; }

 private:
  double sigma_;
  double ratio_;
};

/// The shift-invert operator of Spectra's SymGEigsShiftSolver (rows, cols, set_shift,
/// perform_op) on the pencil in square-root form. set_shift factors
/// A = [S; T; sqrt(-sigma) Q] by banded Givens QR, so R^T R = K + T^T T - sigma M with the
/// backward error of the rows, not of the assembled matrix (docs/modal_accuracy.md, Sec. 3).
/// Without compression a solve is two banded triangular solves. A compressive axial force
/// adds -C^T C, which no sum of squares holds: the solve is then preconditioned conjugate
/// gradients on H = R^T R - C^T C with R^T R as preconditioner, products in factored form
/// (Saad 2003, "Iterative Methods for Sparse Linear Systems", alg. 9.1). Its convergence
/// factor is set by nu = lambda_max(C^T C, R^T R) < 1, which set_shift estimates by Lanczos
/// and bounds (nu <= max_ratio, else ShiftError); a non-positive curvature p^T H p met
/// during a solve also throws ShiftError.
class SquareRootShiftInvert {
 public:
  using Scalar = double;
  /// `max_ratio` bounds nu (0.5: PCG's condition number is at most 2); it must lie in
  /// (0, 0.99] (numerics::ParameterError naming "max_ratio"), and nu >= 1, an indefinite
  /// operator, is refused with ShiftError at any bound.
  explicit SquareRootShiftInvert(const SquareRootPencil& pencil, double max_ratio = 0.5);

  Eigen::Index rows() const { return n_; }
  Eigen::Index cols() const { return n_; }
  /// Factors at sigma < 0 (again only if sigma changed) and, with compression, bounds nu.
  void set_shift(double sigma);
  double shift() const { return sigma_; }
  /// nu at the current shift (0 without compression).
  double compression_ratio() const { return nu_; }
  /// y_out = (K + K_G - sigma M)^{-1} x_in.
  void perform_op(const double* x_in, double* y_out);
  /// x = (K + K_G - sigma M)^{-1} b.
  void solve(const Eigen::VectorXd& b, Eigen::VectorXd& x);
  /// Conjugate-gradient iterations over all solves so far.
  long pcg_iterations() const { return pcg_iterations_; }
  const BandedQR& factor() const { return qr_; }

 private:
  void estimate_ratio();

  const SquareRootPencil& pencil_;
  int n_;
  double max_ratio_;
  double sigma_ = 0.0;
  bool factored_ = false;
  double nu_ = 0.0;
  long pcg_iterations_ = 0;
  BandedQR qr_;
  Eigen::VectorXd r_, z_, p_, scratch_, b_, x_;
};

}  // namespace vmbeam::fem
