// The part of the rocket's axial and lateral systems they share: M(t), K, rigid relief.
#pragma once

#include <Eigen/Dense>
#include <memory>
#include <span>
#include <vector>

#include "dynamics/integrators/second_order_system.h"
#include "fem/rigid_modes.h"
#include "fem/structural_matrices.h"

namespace vmbeam::dyn {

/// One displacement field of the free-free body as a SecondOrderSystem in body axes.
/// Owns the field's matrices on one pattern; the derived system decides K(t) and f(t).
class FieldSystem : public SecondOrderSystem {
 public:
  /// `line_mass`: the line mass at the Gauss points, shared with the other field of the
  /// same body and rule so that a non-separable grain is evaluated once per time (the
  /// transient's set-up makes one for both); null: the system makes its own. Throws
  /// std::invalid_argument when it belongs to another body or rule.
  FieldSystem(const fem::Body& body, fem::Field field, fem::MassScheme scheme, int quadrature_points,
              bool mass_rate_term, std::shared_ptr<fem::LineMassSampler> line_mass = nullptr);

  Eigen::Index size() const override { return sm_.size(); }
  /// M(t), formed on first use after an update when the mass is a scaled constant matrix.
  const SparseMatrix& mass() const override;
  /// {a(t), M_1} when M(t) = a(t) M_1 (fem::StructuralMatrices::mass_is_scaled), else {1, M}.
  ScaledMatrix scaled_mass() const override;
  const SparseMatrix& damping() const override { return C_; }
  const SparseMatrix& stiffness() const override { return K_; }
  const Eigen::VectorXd& force() const override { return f_; }
  double highest_frequency() const override;
  /// C is dM/dt with the mass-rate term and zero without it.
  bool has_damping() const override { return mass_rate_term_; }

  const fem::StructuralMatrices& matrices() const { return sm_; }
  /// The line-mass sampler M(t) is refilled from (shared or the system's own).
  const std::shared_ptr<fem::LineMassSampler>& line_mass_sampler() const { return line_mass_; }
  const fem::RigidBasis& rigid() const { return rigid_; }
  /// Time of the last update.
  double time() const { return t_; }
  /// The elastic part of a displacement (or velocity) field: the rigid motion removed in
  /// the M(t) inner product, i.e. measured from the mean axes (paper: int m phi = 0,
  /// int m x psi = 0), which for a burning non-uniform grain move relative to the case.
  void remove_rigid(const Eigen::VectorXd& w, Eigen::VectorXd& elastic) const;
  /// The same, also writing the rigid coordinates c = (R^T M R)^{-1} R^T M w that were
  /// removed (w = R c + elastic; sized like R's columns): for the axial field c is the
  /// m-weighted mean displacement (1/M) int m w dx.
  void remove_rigid(const Eigen::VectorXd& w, Eigen::VectorXd& elastic, Eigen::VectorXd& rigid) const;
  /// 1/2 w' K w of an elastic field w (remove_rigid's output) with K at the last update:
  /// the strain energy in body axes (K_G(P) does not annihilate the rigid rotation, so w must
  /// be the elastic part, not the field itself).
  double strain_energy(const Eigen::VectorXd& elastic) const;
  /// 1/2 w_e' M w_e of the elastic part w_e = w - R c of a velocity field w, without forming
  /// w_e, and the rigid coordinates c (as remove_rigid writes them). With b = R' M w and
  /// c = (R' M R)^{-1} b, the M-orthogonal split gives w_e' M w_e = w' M w - c' b; where the
  /// rigid part is the larger share of w' M w that difference would lose digits, so w_e is
  /// then formed and its own form taken (docs/benchmark.md, "The output row").
  double elastic_kinetic_energy(const Eigen::VectorXd& w, Eigen::VectorXd& rigid) const;

 protected:
  /// Refills M(t) (and C = dM/dt with the mass-rate term) and the rigid-body projection.
  void update_mass(double t);
  /// f = f_ext - M R (R^T M R)^{-1} R^T f_ext: the external load plus the inertial relief
  /// of the rigid acceleration it causes (paper 5.9: -m (Xddot + g sin theta) with 5.8),
  /// so the elastic loads are self-equilibrated in body axes.
  void set_relieved_force(const Eigen::VectorXd& f_ext);
  /// The axial force at the Gauss points used for the frequency bound (lateral only).
  virtual std::span<const double> tension_at_gauss_points() const { return {}; }
  /// R^T M R at the last update (for the axial field, the total mass).
  const Eigen::MatrixXd& rigid_gram() const {
    ensure_projection();
    return G_;
  }

  fem::StructuralMatrices sm_;
  fem::RigidBasis rigid_;
  mutable SparseMatrix M_;  // formed lazily from mass_scale_ when mass_pending_ (mass())
  SparseMatrix C_, K_;
  Eigen::VectorXd f_;
  double t_ = 0.0;

 private:
  /// Computes M R and R^T M R for the current M, once per update and only when asked: a
  /// field with no external load (the lateral one without gimbal) never needs them in a step.
  void ensure_projection() const;
  /// b = R' M w and c = (R' M R)^{-1} b, the projection current (outputs only).
  void rigid_coordinates(const Eigen::VectorXd& w, Eigen::VectorXd& b, Eigen::VectorXd& c) const;
  /// elastic = w - R c.
  void subtract_rigid(const Eigen::VectorXd& w, const Eigen::VectorXd& c, Eigen::VectorXd& elastic) const;

  bool mass_rate_term_;
  double mass_scale_ = 1.0;            // a(t) of M = a(t) M_1 at the last update
  mutable bool mass_pending_ = false;  // M_ not yet formed for the last update
  std::shared_ptr<fem::LineMassSampler> line_mass_;
  mutable bool projection_current_ = false;
  // With a separable mass (fem::StructuralMatrices::mass_is_separable) M R and R^T M R are
  // the same combination of the terms' products, precomputed once: M_0 R, M_k R and their
  // R^T products.
  std::vector<Eigen::MatrixXd> term_MR_, term_G_;
  mutable Eigen::MatrixXd MR_;  // M R
  mutable Eigen::MatrixXd G_;   // R^T M R
  mutable Eigen::LDLT<Eigen::MatrixXd> G_ldlt_;
  Eigen::VectorXd rigid_coef_;  // scratch of the rigid size
  mutable Eigen::VectorXd rigid_scratch_;  // the same for remove_rigid (called at outputs)
  mutable Eigen::VectorXd rigid_rhs_;      // R' M w of rigid_coordinates
  mutable Eigen::VectorXd elastic_scratch_;  // w_e of elastic_kinetic_energy's fallback
  bool tridiagonal_ = false;  // the pattern M, C and K share is tridiagonal (the axial chain)
  std::vector<fem::StructuralMatrices::ElementEigenBound> bounds0_;
  std::vector<double> m0_q_;    // m at the Gauss points at t0, for the bound's mass ratio
};

}  // namespace vmbeam::dyn
