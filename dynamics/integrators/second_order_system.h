// The second-order system M(t) a + C(t) v + K(t) u = f(t) that the integrators advance.
#pragma once

#include <Eigen/Core>
#include <Eigen/SparseCore>

namespace vmbeam::dyn {

/// Column-major compressed sparse matrix; all matrices of one system share one pattern.
using SparseMatrix = Eigen::SparseMatrix<double>;

/// The only view the integrators have of a model: matrices and load at a time t. Whether M is
/// lumped (zero off-diagonal values on the shared pattern) is the system's business.
class SecondOrderSystem {
 public:
  virtual ~SecondOrderSystem() = default;

  /// Number of unknowns.
  virtual Eigen::Index size() const = 0;

  /// Refills M, C, K and f in place for time t (no allocation, pattern unchanged).
  virtual void update(double t) = 0;

  /// The matrices at the last update time. All three share ONE sparsity pattern (identical
  /// outerIndex/innerIndex arrays, full symmetric storage), so combinations are formed on the
  /// value arrays.
  virtual const SparseMatrix& mass() const = 0;
  /// M = scale * matrix at the last update time (same pattern as mass()).
  struct ScaledMatrix {
    double scale = 1.0;
    const SparseMatrix* matrix = nullptr;
  };
  /// M as a scale times a matrix: {1, &mass()} unless the system's mass is a constant matrix
  /// scaled in time, which spares the integrators a pass forming M (a system may then form
  /// mass() only when asked for it).
  virtual ScaledMatrix scaled_mass() const { return {1.0, &mass()}; }
  /// Damping matrix C at the last update time (same pattern as mass()).
  virtual const SparseMatrix& damping() const = 0;
  /// Stiffness matrix K at the last update time (same pattern as mass()).
  virtual const SparseMatrix& stiffness() const = 0;
  /// Load vector f at the last update time.
  virtual const Eigen::VectorXd& force() const = 0;

  /// False when C(t) is zero for all t (its values may then be skipped); true is always safe.
  virtual bool has_damping() const { return true; }

  /// True if M, C and K are symmetric for all t (the effective matrix then symmetric
  /// positive definite): Cholesky backends, which refuse a matrix that is not symmetric.
  /// False for a skew (gyroscopic) damping or a non-symmetric (follower-load) stiffness: LU
  /// backends. Read once, when the integrator analyses the pattern.
  virtual bool symmetric() const { return true; }

  /// An upper bound of the highest natural frequency sqrt(lambda_max(K, M)) at the last
  /// update (rad/time), for the explicit stability limit.
  virtual double highest_frequency() const = 0;
};

}  // namespace vmbeam::dyn

namespace vmbeam::dyn {

/// A system whose matrices depend on the state: M(t) a + g(t, u, v) = f(t). The implicit
/// integrators solve each step by Newton's method, refilling at every iterate (u, v):
/// damping() and stiffness() are then the tangents C_T = dg/dv and K_T = dg/du, and
/// internal_force() is g itself (for a linear system g = C v + K u). M depends on t only.
class StateDependentSystem : public SecondOrderSystem {
 public:
  /// Refills M(t), f(t), g(t, u, v) and the tangents C_T, K_T in place (no allocation,
  /// pattern unchanged).
  virtual void update(double t, const Eigen::VectorXd& u, const Eigen::VectorXd& v) = 0;
  /// g(t, u, v) at the last update.
  virtual const Eigen::VectorXd& internal_force() const = 0;
  using SecondOrderSystem::update;
};

}  // namespace vmbeam::dyn
