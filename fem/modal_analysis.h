// Frozen-time modal analysis K phi = w^2 M phi of a free-free body with Spectra.
#pragma once

#include <Eigen/Dense>
#include <Eigen/SparseCore>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

#include "fem/field.h"
#include "fem/mesh.h"
#include "fem/structural_matrices.h"

namespace vmbeam::fem {

/// One eigenpair, shape normalized to unit generalized mass phi^T M phi = 1.
///
/// Sign convention: the translational displacement of the mode's field (y for a lateral
/// mode, u for an axial one) at the forward end x = +L/2 is positive; where it is zero to
/// 1e-6 of the largest translational entry, the largest entry (the most forward of equal
/// ones) is positive. So a shape does not flip with the mesh.
struct Mode {
  double eigenvalue = 0.0;     ///< w^2 (negative would mean a buckled, unstable state)
  double omega = 0.0;          ///< sign(w^2) sqrt(|w^2|), rad/time
  double rigid_content = 0.0;  ///< M-weighted share of the shape in the rigid subspace, 0..1
  /// Shift-invert residual ||phi - (w^2 - sigma) (K - sigma M)^{-1} M phi||_M (phi^T M phi
  /// = 1) through the solver that found the mode (the square-root form's solver for an
  /// element model, whose residual stays meaningful at any conditioning).
  double residual = 0.0;
  /// Estimate of |w^2 - the exact eigenvalue of the element model|: the Rayleigh
  /// quotient's round-off plus the residual's share (Temple's inequality)
  /// (docs/modal_accuracy.md, Sec. 5). An exact rigid mode (a translation, or the rotation
  /// without prestress: zero-energy motions of the element model, deflated from the
  /// eigensolver) has w^2 = 0 and error 0.
  double eigenvalue_error = 0.0;
  std::string field;           ///< "axial" or "lateral": where its kinetic energy lies
  Eigen::VectorXd shape;
};

/// Rigid modes (a rigid content above the threshold, whatever their frequency: under an
/// axis-fixed axial prestress the rigid rotation has w > 0) and flexible modes, ascending.
struct ModalResult {
  std::vector<Mode> rigid;
  std::vector<Mode> flexible;
  double shift = 0.0;  ///< the shift sigma used (< 0)
  /// The a-priori estimate 20 q^2, q^2 = eps^2 lambda_mean / |sigma| (lambda_mean the
  /// mass-weighted mean of the element eigenvalue bounds), of the round-off of the
  /// frequencies relative to sqrt(|sigma|) (docs/modal_accuracy.md, Sec. 5), checked
  /// against ModalOptions::accuracy before any factorization.
  double accuracy_estimate = 0.0;
  int rigid_count(const std::string& field) const;
};

struct ModalOptions {
  int count = 6;                 ///< flexible modes wanted
  double rigid_threshold = 0.5;  ///< rigid content above which a mode is called rigid
  double tolerance = 1e-12;      ///< Spectra's relative convergence tolerance
  int max_iterations = 2000;
  /// Relative accuracy of every reported frequency w against the element model's exact one
  /// (the discretization error is not included): 0.5 |d(w^2)| / max(|w^2|, accuracy |sigma|)
  /// (|sigma| is about the first flexible w^2, so a w^2 near zero is checked absolutely).
  double accuracy = 1e-6;
  /// Largest M-inner product of two computed unit modes.
  double orthogonality = 1e-8;
  /// false: the caller has run check_modal_accuracy on the same problem (solve_modes then
  /// skips it and leaves ModalResult::accuracy_estimate at 0 for the caller to fill).
  bool a_priori = true;
};

/// A frequency could not be computed to ModalOptions::accuracy: the mesh is too fine for
/// double precision (a priori, before any factorization) or a computed mode failed its
/// check. Carries what failed, the estimate against its limit, the element count and the
/// segment to coarsen (the largest contributor to the a-priori estimate; else the segment of
/// the shortest element).
class ModalAccuracyError : public std::runtime_error {
 public:
  enum class Check { a_priori, convergence, residual, orthogonality, rigid_count, shift };
  ModalAccuracyError(Check check, double estimate, double limit, int elements, int segment,
                     const std::string& detail);
  Check check() const { return check_; }
  double estimate() const { return estimate_; }
  double limit() const { return limit_; }
  int elements() const { return elements_; }
  int segment() const { return segment_; }
  /// Why, in words, without the numbers above ("the a-priori round-off estimate", ...).
  const std::string& detail() const { return detail_; }

 private:
  Check check_;
  double estimate_;
  double limit_;
  int elements_;
  int segment_;
  std::string detail_;
};

/// The lowest `options.count` flexible modes and the rigid modes of one field of an element
/// model at time t, with the axial force P_q at sm.quadrature_x() prestressing the lateral
/// dofs (empty: unstressed). M is the assembled mass at t (sm.fill_mass).
///
/// The pencil is never assembled: K, K_G and M are held as sums of squares of element rows
/// (SquareRootPencil), K + K_G(P >= 0) - sigma M is factored by banded Givens QR, a
/// compressive part of P is handled by preconditioned CG (SquareRootShiftInvert), and
/// shift-invert Lanczos (Spectra's SymEigsSolver on R_M H^{-1} R_M^T, M = R_M^T R_M) runs on
/// that operator with the exact rigid modes deflated; eigenvalues are Rayleigh quotients in
/// the square-root form. The round-off of a frequency is then of order eps^2 lambda_max
/// instead of eps lambda_max (docs/modal_accuracy.md). sigma < 0 comes from the Rayleigh
/// quotient of a smooth non-rigid trial shape and is lowered while a compressive P takes
/// more than half of the stiffness. Throws ModalAccuracyError before any factorization when
/// the a-priori estimate exceeds options.accuracy, and when a computed mode's error
/// estimate exceeds it, when two modes (rigid ones included) are not M-orthogonal, or when
/// the rigid count is wrong (one axial, two lateral rigid motions).
ModalResult solve_modes(const StructuralMatrices& sm, const SparseMatrix& M, double t,
                        std::span<const double> P_q, const ModalOptions& options);

/// The a-priori round-off estimate of solve_modes on the same arguments (ModalResult::
/// accuracy_estimate, sigma from the trial shapes), without any factorization. Throws ModalAccuracyError when it
/// exceeds options.accuracy: a caller with several fields checks them all before solving any.
double check_modal_accuracy(const StructuralMatrices& sm, const SparseMatrix& M, double t,
                            std::span<const double> P_q, const ModalOptions& options);

/// The same on assembled matrices (K with any K_G included), by a CHOLMOD factor of
/// K - sigma M: a check for small, well-conditioned models. Its round-off is of order
/// eps lambda_max, so the element models of vmbeam use the overload above. Lowers sigma
/// while the factor is not positive definite; the rigid count is checked.
ModalResult solve_modes(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                        const Mesh& mesh, Field field, const ModalOptions& options);

/// The largest system solve_modes_general takes (dofs): its dense QR algorithm costs
/// about 25 n^3 flops and 3 n^2 doubles.
inline constexpr int max_dense_modal_size = 3000;

/// K phi = lambda M phi for a K that need not be symmetric (follower end loads,
/// fem::FollowerEndLoads), M symmetric positive definite: M = L L^T, the standard problem
/// L^-1 K L^-T z = lambda z by Eigen's dense real Schur (EigenSolver), phi = L^-T z. Dense on
/// purpose: a follower-loaded free-free body has a defective double zero (the rotation maps
/// onto the translation, docs/flow_terms.md Sec. 6), on which a Krylov shift-invert solver
/// converges poorly and to ill-defined vectors, and at the sizes of a slender-body model
/// (a few hundred dofs) the dense solve takes milliseconds. When the rigid subspace is
/// invariant (K R = M R X, as under follower loads) it is deflated exactly: the rigid
/// eigenvalues are those of X and their shapes the M-orthogonal rigid motions, the flexible
/// ones come from the complement. Eigenvalues are the real parts
/// (a complex pair, i.e. flutter, keeps its real part and reports |Im lambda| in
/// eigenvalue_error); shapes are the real parts of the eigenvectors, M-normalized;
/// `residual` is ||K phi - lambda M phi|| / (||K phi|| + |lambda| ||M phi||). The rigid
/// count is checked as in solve_modes. More than max_dense_modal_size dofs throw
/// numerics::ParameterError naming "dofs".
ModalResult solve_modes_general(const Eigen::SparseMatrix<double>& K, const Eigen::SparseMatrix<double>& M,
                                const Mesh& mesh, Field field, const ModalOptions& options);

}  // namespace vmbeam::fem
