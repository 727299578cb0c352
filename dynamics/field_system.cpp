#include "dynamics/field_system.h"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "dynamics/integrators/pattern_ops.h"

namespace vmbeam::dyn {

namespace {

// out = M R over the compressed arrays (R has one or two columns; Eigen's general
// sparse-dense product costs several times more at this size).
// Column by column through raw pointers (R and out column-major, R.rows() rows): each entry
// of out takes its terms in the order of the general loop, so the same doubles.
void sparse_times(const SparseMatrix& M, const Eigen::MatrixXd& R, Eigen::MatrixXd& out) {
  out.setZero();
  const int* outer = M.outerIndexPtr();
  const int* inner = M.innerIndexPtr();
  const double* val = M.valuePtr();
  const Eigen::Index n = R.rows();
  for (Eigen::Index c = 0; c < R.cols(); ++c) {
    const double* r = R.data() + c * n;
    double* o = out.data() + c * n;
    for (Eigen::Index j = 0; j < M.cols(); ++j) {
      const double rj = r[j];
      for (int k = outer[j]; k < outer[j + 1]; ++k) o[inner[k]] += val[k] * rj;
    }
  }
}

// True when A's pattern is exactly tridiagonal (n >= 2), column by column in row order: the
// axial field's chain of linear bars.
bool is_tridiagonal(const SparseMatrix& A) {
  const int n = static_cast<int>(A.cols());
  if (n < 2 || A.rows() != n || !A.isCompressed()) return false;
  const int* outer = A.outerIndexPtr();
  const int* inner = A.innerIndexPtr();
  for (int j = 0; j < n; ++j) {
    const int first = std::max(j - 1, 0), last = std::min(j + 1, n - 1);
    if (outer[j + 1] - outer[j] != last - first + 1) return false;
    for (int k = outer[j], r = first; k < outer[j + 1]; ++k, ++r)
      if (inner[k] != r) return false;
  }
  return true;
}

// 1/2 x' A x of a symmetric tridiagonal A (is_tridiagonal): sum_j A_jj x_j^2 +
// 2 A_{j+1,j} x_j x_{j+1}, column j's diagonal at outer[j] + (j > 0) and the value below it
// next. No index loads and no per-column set-up, about a quarter of the general form's work.
double tridiagonal_form(const SparseMatrix& A, const Eigen::VectorXd& x) {
  const int n = static_cast<int>(A.cols());
  const int* __restrict outer = A.outerIndexPtr();
  const double* __restrict a = A.valuePtr();
  const double* __restrict xs = x.data();
  double diagonal = a[0] * xs[0] * xs[0];
  double below = a[1] * xs[0] * xs[1];
  for (int j = 1; j < n - 1; ++j) {
    const double* c = a + outer[j] + 1;
    diagonal += c[0] * xs[j] * xs[j];
    below += c[1] * xs[j] * xs[j + 1];
  }
  diagonal += a[outer[n - 1] + 1] * xs[n - 1] * xs[n - 1];
  return 0.5 * diagonal + below;
}

// 1/2 x' A x: the tridiagonal form where the pattern allows, else the full form by columns
// (on these chains' short columns faster than one over the upper triangle, whose per-column
// set-up costs more than the products it saves).
double half_form(const SparseMatrix& A, bool tridiagonal, const Eigen::VectorXd& x) {
  return tridiagonal ? tridiagonal_form(A, x) : 0.5 * quadratic_form(A, x);
}

}  // namespace

FieldSystem::FieldSystem(const fem::Body& body, fem::Field field, fem::MassScheme scheme,
                         int quadrature_points, bool mass_rate_term,
                         std::shared_ptr<fem::LineMassSampler> line_mass)
    : sm_(body, field, scheme, quadrature_points),
      rigid_(fem::rigid_basis(body.mesh(), field)),
      M_(sm_.assembler().zero_matrix()),
      C_(sm_.assembler().zero_matrix()),
      K_(sm_.assembler().zero_matrix()),
      f_(Eigen::VectorXd::Zero(sm_.size())),
      mass_rate_term_(mass_rate_term),
      line_mass_(line_mass ? std::move(line_mass) : std::make_shared<fem::LineMassSampler>(body, quadrature_points)),
      MR_(sm_.size(), rigid_.vectors.cols()),
      G_(rigid_.vectors.cols(), rigid_.vectors.cols()),
      G_ldlt_(rigid_.vectors.cols()),
      rigid_coef_(rigid_.vectors.cols()),
      rigid_scratch_(rigid_.vectors.cols()),
      rigid_rhs_(rigid_.vectors.cols()),
      elastic_scratch_(sm_.size()) {
  if (&line_mass_->body() != &body || line_mass_->quadrature_points() != quadrature_points)
    throw std::invalid_argument("field system: the line-mass sampler belongs to another body or Gauss rule");
  bounds0_ = sm_.element_eigen_bounds(0.0);
  tridiagonal_ = is_tridiagonal(M_);
  const auto& xq = sm_.quadrature_x();
  const int nq = sm_.quadrature_points();
  m0_q_.resize(xq.size());
  for (std::size_t i = 0; i < xq.size(); ++i) m0_q_[i] = body.line_mass(static_cast<int>(i) / nq, xq[i], 0.0);
  if (sm_.mass_is_separable()) {
    // M(t) = M_0 + sum_k a_k(t) M_k, so M R and R^T M R combine the same way (term -1 is M_0).
    SparseMatrix A = sm_.assembler().zero_matrix();
    const Eigen::MatrixXd& R = rigid_.vectors;
    for (int k = -1; k < sm_.mass_term_count(); ++k) {
      sm_.mass_term(k, A);
      Eigen::MatrixXd AR(size(), R.cols());
      sparse_times(A, R, AR);
      term_G_.push_back(R.transpose() * AR);
      term_MR_.push_back(std::move(AR));
    }
  }
}

void FieldSystem::update_mass(double t) {
  t_ = t;
  // A separable mass needs no Gauss-point values (a combination of precomputed terms); a
  // scaled constant one is not even formed until asked for (mass()): the integrators take
  // it as a(t) M_1 (scaled_mass()), and on a large mesh the pass writing M is memory traffic.
  mass_pending_ = false;
  if (sm_.mass_is_scaled()) {
    mass_scale_ = sm_.mass_scale(t);
    mass_pending_ = true;
  } else if (sm_.mass_is_separable()) {
    sm_.fill_mass(t, M_);
  } else {
    sm_.fill_mass(t, line_mass_->at(t), M_);
  }
  // The mass-rate term d(m v)/dt = m a + (dm/dt) v puts dM/dt in the damping slot. It is
  // off by default: burned propellant leaves with no velocity relative to the case
  // (paper 4.2; the m_C v_C terms of 3.13 and 3.25 vanish), so the inertia is m a only.
  if (mass_rate_term_) sm_.fill_mass_rate(t, C_);
  projection_current_ = false;
}

const SparseMatrix& FieldSystem::mass() const {
  if (mass_pending_) {
    // The values fill_mass writes for M = a M_1 (the same product, so the same doubles).
    const double a = mass_scale_;
    const double* m1 = sm_.unit_mass().valuePtr();
    double* v = M_.valuePtr();
    const Eigen::Index nnz = M_.nonZeros();
    for (Eigen::Index i = 0; i < nnz; ++i) v[i] = a * m1[i];
    mass_pending_ = false;
  }
  return M_;
}

SecondOrderSystem::ScaledMatrix FieldSystem::scaled_mass() const {
  if (sm_.mass_is_scaled()) return {mass_scale_, &sm_.unit_mass()};
  return {1.0, &mass()};
}

void FieldSystem::ensure_projection() const {
  if (projection_current_) return;
  if (!term_MR_.empty()) {
    const std::span<const double> a = sm_.mass_coefficients();
    MR_ = term_MR_[0];
    G_ = term_G_[0];
    for (std::size_t k = 0; k < a.size(); ++k) {
      MR_.noalias() += a[k] * term_MR_[k + 1];
      G_.noalias() += a[k] * term_G_[k + 1];
    }
  } else {
    sparse_times(mass(), rigid_.vectors, MR_);
    G_.noalias() = rigid_.vectors.transpose() * MR_;
  }
  G_ldlt_.compute(G_);
  projection_current_ = true;
}

void FieldSystem::set_relieved_force(const Eigen::VectorXd& f_ext) {
  if (f_ext.isZero(0.0)) {  // nothing to relieve: skip the projection
    f_.setZero();
    return;
  }
  ensure_projection();
  rigid_coef_.noalias() = rigid_.vectors.transpose() * f_ext;
  rigid_coef_ = G_ldlt_.solve(rigid_coef_);
  f_ = f_ext;
  f_.noalias() -= MR_ * rigid_coef_;
}

void FieldSystem::remove_rigid(const Eigen::VectorXd& w, Eigen::VectorXd& elastic) const {
  remove_rigid(w, elastic, rigid_scratch_);
}

namespace {

// A field at rest and undeformed (the lateral field of a deck with no side load, gimbal or
// initial shape stays exactly zero): its rigid coordinates, elastic part and energies are
// zero, the same doubles the products would give, at the cost of a look at its first value.
bool all_zero(const Eigen::VectorXd& w) {
  return std::all_of(w.data(), w.data() + w.size(), [](double v) { return v == 0.0; });
}

}  // namespace

void FieldSystem::remove_rigid(const Eigen::VectorXd& w, Eigen::VectorXd& elastic, Eigen::VectorXd& rigid) const {
  if (all_zero(w)) {
    rigid.setZero();
    elastic.setZero();
    return;
  }
  rigid_coordinates(w, rigid_rhs_, rigid);
  subtract_rigid(w, rigid, elastic);
}

void FieldSystem::rigid_coordinates(const Eigen::VectorXd& w, Eigen::VectorXd& b, Eigen::VectorXd& c) const {
  ensure_projection();
  // One or two columns: dot products, not the general matrix-vector product's set-up.
  for (Eigen::Index k = 0; k < MR_.cols(); ++k) b[k] = MR_.col(k).dot(w);
  if (b.size() == 1) {
    c[0] = b[0] / G_(0, 0);  // what the 1 x 1 LDL^T solve divides by
  } else {
    c = b;
    G_ldlt_.solveInPlace(c);
  }
}

void FieldSystem::subtract_rigid(const Eigen::VectorXd& w, const Eigen::VectorXd& c, Eigen::VectorXd& elastic) const {
  elastic = w;
  for (Eigen::Index k = 0; k < c.size(); ++k) elastic.noalias() -= c[k] * rigid_.vectors.col(k);
}

double FieldSystem::strain_energy(const Eigen::VectorXd& elastic) const {
  if (all_zero(elastic)) return 0.0;
  return half_form(K_, tridiagonal_ && symmetric(), elastic);
}

double FieldSystem::elastic_kinetic_energy(const Eigen::VectorXd& w, Eigen::VectorXd& rigid) const {
  if (all_zero(w)) {
    rigid.setZero();
    return 0.0;
  }
  rigid_coordinates(w, rigid_rhs_, rigid);
  const SecondOrderSystem::ScaledMatrix M = scaled_mass();
  const double total = M.scale * half_form(*M.matrix, tridiagonal_, w);
  const double rigid_part = 0.5 * rigid.dot(rigid_rhs_);
  if (rigid_part <= 0.5 * total) return total - rigid_part;  // at most one bit lost
  subtract_rigid(w, rigid, elastic_scratch_);
  return M.scale * half_form(*M.matrix, tridiagonal_, elastic_scratch_);
}

double FieldSystem::highest_frequency() const {
  // M_e(t) >= r M_e(0) with r the smallest ratio m(x, t) / m(x, 0) over the Gauss points,
  // so the bound at t0 divided by r bounds the frequencies at t (fem::StructuralMatrices).
  // The values at t are those M(t) was refilled from (evaluated once per time).
  const std::span<const double> m = line_mass_->at(t_);
  double r = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < m.size(); ++i) {
    if (m0_q_[i] > 0.0) r = std::min(r, m[i] / m0_q_[i]);
  }
  if (!std::isfinite(r) || r <= 0.0) return std::numeric_limits<double>::infinity();
  return sm_.highest_frequency_bound(bounds0_, r, tension_at_gauss_points());
}

}  // namespace vmbeam::dyn
