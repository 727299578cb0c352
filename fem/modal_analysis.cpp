#include "fem/modal_analysis.h"

#include <Spectra/MatOp/SparseSymMatProd.h>
#include <Spectra/SymEigsSolver.h>
#include <Spectra/SymGEigsShiftSolver.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include <Eigen/Eigenvalues>

#include "fem/cholmod_shift_invert.h"
#include "fem/rigid_modes.h"
#include "fem/square_root_pencil.h"
#include "fem/square_root_shift_invert.h"
#include "numerics/gauss_legendre.h"
#include "numerics/number_text.h"
#include "numerics/parameter_error.h"

namespace vmbeam::fem {

int ModalResult::rigid_count(const std::string& f) const {
  return static_cast<int>(std::count_if(rigid.begin(), rigid.end(),
                                        [&](const Mode& m) { return m.field == f; }));
}

namespace {

const char* check_name(ModalAccuracyError::Check c) {
  switch (c) {
    case ModalAccuracyError::Check::a_priori: return "a-priori round-off estimate";
    case ModalAccuracyError::Check::convergence: return "eigensolver convergence";
    case ModalAccuracyError::Check::residual: return "mode residual";
    case ModalAccuracyError::Check::orthogonality: return "mode orthogonality";
    case ModalAccuracyError::Check::rigid_count: return "rigid-mode count";
    case ModalAccuracyError::Check::shift: return "shift";
  }
  return "";
}

}  // namespace

ModalAccuracyError::ModalAccuracyError(Check check, double estimate, double limit, int elements,
                                       int segment, const std::string& detail)
    : std::runtime_error(std::string("modes: ") + check_name(check) + " " + numerics::number_text(estimate) +
                         " exceeds " + numerics::number_text(limit) + " at " + std::to_string(elements) +
                         " elements: " + detail),
      check_(check),
      estimate_(estimate),
      limit_(limit),
      elements_(elements),
      segment_(segment),
      detail_(detail) {}

namespace {

using SpMat = Eigen::SparseMatrix<double>;
constexpr double eps = std::numeric_limits<double>::epsilon();

// Removes the rigid part of v in the M inner product.
Eigen::VectorXd deflate(const SpMat& M, const Eigen::MatrixXd& R, const Eigen::VectorXd& v) {
  const Eigen::MatrixXd MR = M * R;
  const Eigen::VectorXd c = (R.transpose() * MR).ldlt().solve(MR.transpose() * v);
  return v - R * c;
}

// Smooth non-rigid trial shapes: u = x (first axial mode-like), y = x^2 (first bending
// mode-like). Their Rayleigh quotients exceed the first flexible w^2 by about 1.2 and 1.44
// on a uniform body, so -min(R) is a shift of the order of the lowest flexible eigenvalue:
// far enough from zero for a well-conditioned factor, near enough for fast convergence.
template <class Quotient>
double trial_quotient(const SpMat& M, const Mesh& mesh, Field field, const Eigen::MatrixXd& R,
                      Quotient&& quotient) {
  const int dpn = dofs_per_node(field);
  const Eigen::Index n = M.rows();
  double best = std::numeric_limits<double>::infinity();
  auto try_trial = [&](const Eigen::VectorXd& raw) {
    const Eigen::VectorXd v = deflate(M, R, raw);
    if (v.dot(M * v) > 0.0) best = std::min(best, std::abs(quotient(v)));
  };
  const double L = mesh.length();
  if (has_axial(field)) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < mesh.node_count(); ++i) v(i * dpn + axial_offset(field)) = mesh.x[i] / L;
    try_trial(v);
  }
  if (has_lateral(field)) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
    const int o = lateral_offset(field);
    for (int i = 0; i < mesh.node_count(); ++i) {
      v(i * dpn + o) = mesh.x[i] * mesh.x[i] / (L * L);
      v(i * dpn + o + 1) = 2.0 * mesh.x[i] / (L * L);
    }
    try_trial(v);
  }
  return (std::isfinite(best) && best > 0.0) ? best : 1.0;
}

// Which field carries the mode's kinetic energy (M is block diagonal between the axial
// and lateral dofs of a frame, so the split is exact).
std::string dominant_field(const SpMat& M, const Eigen::VectorXd& phi, Field field) {
  if (field != Field::frame) return field == Field::axial ? "axial" : "lateral";
  Eigen::VectorXd ax = Eigen::VectorXd::Zero(phi.size());
  for (Eigen::Index i = 0; i < phi.size(); i += 3) ax(i) = phi(i);
  const Eigen::VectorXd lat = phi - ax;
  return ax.dot(M * ax) >= lat.dot(M * lat) ? "axial" : "lateral";
}

// The sign convention of Mode: the translational dof of the mode's field at the forward
// end positive, else the largest (most forward of equals) translational entry positive.
void fix_sign(Eigen::VectorXd& phi, Field field, const std::string& mode_field) {
  const int dpn = dofs_per_node(field);
  const int o = mode_field == "axial" ? axial_offset(field) : lateral_offset(field);
  const Eigen::Index nodes = phi.size() / dpn;
  double largest = 0.0;
  for (Eigen::Index i = 0; i < nodes; ++i) largest = std::max(largest, std::abs(phi(i * dpn + o)));
  Eigen::Index pick = (nodes - 1) * dpn + o;
  if (!(std::abs(phi(pick)) > 1e-6 * largest)) {
    for (Eigen::Index i = nodes - 1; i >= 0; --i) {
      if (std::abs(phi(i * dpn + o)) >= (1.0 - 1e-6) * largest) {
        pick = i * dpn + o;
        break;
      }
    }
  }
  if (phi(pick) < 0.0) phi = -phi;
}

struct Classifier {
  const SpMat& M;
  Field field;
  RigidBasis rb;
  Eigen::MatrixXd MR;
  Eigen::LDLT<Eigen::MatrixXd> G;
  Classifier(const SpMat& M_, const Mesh& mesh, Field f)
      : M(M_), field(f), rb(rigid_basis(mesh, f)), MR(M_ * rb.vectors), G(rb.vectors.transpose() * MR) {}
  double rigid_content(const Eigen::VectorXd& phi) const {
    const Eigen::VectorXd b = MR.transpose() * phi;
    return b.dot(G.solve(b));
  }
};

int finest_segment(const Mesh& mesh) {
  if (mesh.elements.empty()) return 0;
  int e_min = 0;
  for (int e = 1; e < mesh.element_count(); ++e)
    if (mesh.element_length(e) < mesh.element_length(e_min)) e_min = e;
  return mesh.elements[e_min].segment;
}

// Splits the modes into rigid and flexible, checks the rigid count and keeps `count`
// flexible ones.
void classify(std::vector<Mode>& modes, const Classifier& cl, const ModalOptions& options,
              const Mesh& mesh, ModalResult& result) {
  const int n_rigid = static_cast<int>(cl.rb.vectors.cols());
  for (Mode& m : modes) (m.rigid_content > options.rigid_threshold ? result.rigid : result.flexible).push_back(std::move(m));
  if (static_cast<int>(result.rigid.size()) != n_rigid) {
    throw ModalAccuracyError(ModalAccuracyError::Check::rigid_count, static_cast<double>(result.rigid.size()),
                             n_rigid, mesh.element_count(), finest_segment(mesh),
                             "found " + std::to_string(result.rigid.size()) + " rigid-like modes, the free-free body has " +
                                 std::to_string(n_rigid) + " (is the model connected?)");
  }
  if (static_cast<int>(result.flexible.size()) > options.count) result.flexible.resize(options.count);
}

int mode_count(Field field, const Mesh& mesh, const ModalOptions& options, Eigen::Index n) {
  const int n_rigid = static_cast<int>(rigid_basis(mesh, field).vectors.cols());
  const int nev = std::min<int>(options.count + n_rigid, static_cast<int>(n) - 1);
  if (nev <= n_rigid) {
    throw std::invalid_argument("modes: the mesh has too few dofs for " + std::to_string(options.count) +
                                " flexible modes");
  }
  return nev;
}

// The a-priori quantities: the mass-weighted mean of the element bounds of lambda_max (Irons
// 1970, StructuralMatrices::element_eigen_bounds, each under its largest tension),
// sum_e lambda_e m_e / sum_e m_e, and the segment that contributes most to it.
struct APriori {
  double lambda_mean = 0.0;
  int segment = 0;
  double estimate = 0.0;  // 20 q^2
};

APriori element_eigenvalue_mean(const StructuralMatrices& sm, double t, std::span<const double> P_q) {
  const auto bounds = sm.element_eigen_bounds(t);
  const Body& body = sm.body();
  const Mesh& mesh = body.mesh();
  const int nq = sm.quadrature_points();
  const numerics::GaussRule& rule = numerics::gauss_legendre(nq);
  std::vector<double> by_segment(body.segment_count(), 0.0);
  double weighted = 0.0, mass = 0.0;
  for (std::size_t e = 0; e < bounds.size(); ++e) {
    double P_max = 0.0, m_e = 0.0;
    for (int q = 0; q < nq; ++q) {
      if (!P_q.empty()) P_max = std::max(P_max, P_q[e * nq + q]);
      m_e += body.line_mass(static_cast<int>(e), sm.quadrature_x()[e * nq + q], t) * rule.weights[q] * 0.5 *
             mesh.element_length(static_cast<int>(e));
    }
    const double l = (bounds[e].stiffness + P_max * bounds[e].geometric) * m_e;
    weighted += l;
    mass += m_e;
    by_segment[mesh.elements[e].segment] += l;
  }
  APriori a;
  a.lambda_mean = mass > 0.0 ? weighted / mass : 0.0;
  a.segment = static_cast<int>(std::max_element(by_segment.begin(), by_segment.end()) - by_segment.begin());
  return a;
}

// Spectra's standard symmetric problem for the pencil (H, M) with M = R_M^T R_M (the mass
// rows' QR): R_M H^{-1} R_M^T z = z / (lambda - sigma), phi = R_M^{-1} z. Lanczos then needs
// no M products for its inner products. The exact rigid modes, as orthonormal columns Z
// (z = R_M r), are projected out on both sides, so Lanczos works in their complement.
class StandardShiftInvert {
 public:
  using Scalar = double;
  StandardShiftInvert(SquareRootShiftInvert& op, const BandedQR& mass, const Eigen::MatrixXd& Z)
      : op_(op), mass_(mass), Z_(Z), t_(mass.size()), u_(mass.size()), v_(mass.size()) {}
  Eigen::Index rows() const { return mass_.size(); }
  Eigen::Index cols() const { return mass_.size(); }
  void perform_op(const double* x_in, double* y_out) const {
    v_ = Eigen::Map<const Eigen::VectorXd>(x_in, rows());
    if (Z_.cols() > 0) v_ -= Z_ * (Z_.transpose() * v_);
    mass_.multiply_transposed(v_, t_);
    op_.solve(t_, u_);
    mass_.multiply_triangular(u_, v_);
    if (Z_.cols() > 0) v_ -= Z_ * (Z_.transpose() * v_);
    Eigen::Map<Eigen::VectorXd>(y_out, rows()) = v_;
  }

 private:
  SquareRootShiftInvert& op_;
  const BandedQR& mass_;
  const Eigen::MatrixXd& Z_;
  mutable Eigen::VectorXd t_, u_, v_;
};

// The rigid motions that are exact eigenvectors of the element model with w^2 = 0: the
// translations always (their slope and curvature vanish, so K and K_G(P) give zero for any
// P), the rotation only without prestress. Columns of the rigid basis, M-orthonormalized.
Eigen::MatrixXd exact_rigid_modes(const SpMat& M, const RigidBasis& rb, Field field, bool prestressed) {
  std::vector<Eigen::Index> keep;
  for (Eigen::Index c = 0; c < rb.vectors.cols(); ++c) {
    // Column order of rigid_basis: axial translation, lateral translation, rotation.
    const bool rotation = has_lateral(field) && c == rb.vectors.cols() - 1;
    if (!rotation || !prestressed) keep.push_back(c);
  }
  Eigen::MatrixXd E(rb.vectors.rows(), static_cast<Eigen::Index>(keep.size()));
  for (std::size_t k = 0; k < keep.size(); ++k) E.col(static_cast<Eigen::Index>(k)) = rb.vectors.col(keep[k]);
  // Gram-Schmidt in the M inner product, in basis order (translation before rotation).
  for (Eigen::Index k = 0; k < E.cols(); ++k) {
    for (Eigen::Index j = 0; j < k; ++j) E.col(k) -= E.col(j).dot(M * E.col(k)) * E.col(j);
    E.col(k) /= std::sqrt(E.col(k).dot(M * E.col(k)));
  }
  return E;
}

// The vector's share of a Rayleigh quotient's error from its residual: with
// a = (w^2 - sigma) rho, Temple's inequality (Temple 1928; Kato 1949) bounds the distance
// to the eigenvalue by a^2 / gap when the gap to the nearest other eigenvalue exceeds a,
// else by a.
double residual_share(const Mode& m, double sigma, double gap) {
  const double a = (m.eigenvalue - sigma) * m.residual;
  return (gap > a) ? a * a / gap : a;
}

double shift_of(const SquareRootPencil& pencil, const SpMat& M, const Classifier& cl) {
  const Mesh& mesh = pencil.matrices().body().mesh();
  return -trial_quotient(M, mesh, pencil.matrices().field(), cl.rb.vectors,
                         [&](const Eigen::VectorXd& v) { return pencil.rayleigh_quotient(v); });
}

// A priori (docs/modal_accuracy.md, Sec. 5): a unit-mass shape stored in double carries a
// rounding noise of relative size eps in every entry, whose energy is about eps^2 times the
// mass-weighted mean of the element eigenvalues (each element's share of the noise is
// excited up to its own highest mode): q^2 |sigma| with q^2 = eps^2 lambda_mean / |sigma|.
// That floors every Rayleigh quotient. On the paper body the worst mode, the rotation
// pseudo-mode (w^2 ~ |sigma| / 400), has a measured error of about 4 q^2 in w and a per-mode
// estimate (with its margin) of 12 to 25 q^2 from 3e5 to 1e6 elements; 20 q^2 refuses what
// the per-mode check would refuse after the work.
APriori a_priori(const StructuralMatrices& sm, double t, std::span<const double> P_q, double sigma,
                 const ModalOptions& options) {
  APriori ap = element_eigenvalue_mean(sm, t, P_q);
  const double q = eps * std::sqrt(ap.lambda_mean / std::abs(sigma));
  ap.estimate = 20.0 * q * q;
  if (!(ap.estimate <= options.accuracy)) {
    throw ModalAccuracyError(ModalAccuracyError::Check::a_priori, ap.estimate, options.accuracy,
                             sm.body().mesh().element_count(), ap.segment,
                             "the element frequencies are too far above the lowest for double precision");
  }
  return ap;
}

}  // namespace

double check_modal_accuracy(const StructuralMatrices& sm, const SpMat& M, double t, std::span<const double> P_q,
                            const ModalOptions& options) {
  const SquareRootPencil pencil(sm, t, P_q, M);
  const Classifier cl(M, sm.body().mesh(), sm.field());
  return a_priori(sm, t, P_q, shift_of(pencil, M, cl), options).estimate;
}

ModalResult solve_modes(const StructuralMatrices& sm, const SpMat& M, double t, std::span<const double> P_q,
                        const ModalOptions& options) {
  const Mesh& mesh = sm.body().mesh();
  const Field field = sm.field();
  const Eigen::Index n = sm.size();
  const int nev = mode_count(field, mesh, options, n);
  const SquareRootPencil pencil(sm, t, P_q, M);
  const Classifier cl(M, mesh, field);
  const bool prestressed = has_lateral(field) && std::any_of(P_q.begin(), P_q.end(), [](double P) { return P != 0.0; });
  const Eigen::MatrixXd exact = exact_rigid_modes(M, cl.rb, field, prestressed);
  const int n_exact = static_cast<int>(exact.cols());
  // Spectra needs nev < ncv <= n in the complement of the exact modes.
  const int nev_computed = std::min<int>(nev - n_exact, static_cast<int>(n) - n_exact - 2);
  const int ncv = std::min<int>(static_cast<int>(n) - n_exact, std::max(2 * nev_computed + 1, nev_computed + 10));

  ModalResult result;
  result.shift = shift_of(pencil, M, cl);
  const APriori ap = options.a_priori ? a_priori(sm, t, P_q, result.shift, options) : APriori{};
  result.accuracy_estimate = ap.estimate;
  // The segment to coarsen: the one that contributes most to the estimate, or that of the
  // shortest element.
  const int segment = options.a_priori ? ap.segment : finest_segment(mesh);

  SquareRootShiftInvert op(pencil);
  // A compressive P lowers the shift until the factored part dominates (nu <= 1/2).
  for (int attempt = 0;; ++attempt) {
    try {
      op.set_shift(result.shift);
      break;
    } catch (const ShiftError& e) {
      if (attempt >= 20) {
        throw ModalAccuracyError(ModalAccuracyError::Check::shift, e.ratio(), 0.5, mesh.element_count(),
                                 segment, e.what());
      }
      result.shift *= 4.0;
    }
  }
  BandedQR mass_factor(pencil.size(), pencil.bandwidth());
  pencil.factor_mass(mass_factor);
  Eigen::MatrixXd Z(n, n_exact);
  for (int k = 0; k < n_exact; ++k) mass_factor.multiply_triangular(exact.col(k), Z.col(k));
  StandardShiftInvert sop(op, mass_factor, Z);
  Spectra::SymEigsSolver<StandardShiftInvert> eigs(sop, nev_computed, ncv);
  // A deterministic start vector in the complement of the exact modes.
  Eigen::VectorXd start(n);
  for (Eigen::Index i = 0; i < n; ++i) start[i] = 1.0 + 0.5 * std::sin(1.0 + 7.0 * static_cast<double>(i));
  if (n_exact > 0) start -= Z * (Z.transpose() * start);
  eigs.init(start.data());
  try {
    eigs.compute(Spectra::SortRule::LargestAlge, options.max_iterations, options.tolerance,
                 Spectra::SortRule::LargestAlge);
  } catch (const ShiftError& e) {
    throw ModalAccuracyError(ModalAccuracyError::Check::shift, e.ratio(), 0.5, mesh.element_count(), segment,
                             e.what());
  }
  if (eigs.info() != Spectra::CompInfo::Successful) {
    throw ModalAccuracyError(ModalAccuracyError::Check::convergence, static_cast<double>(eigs.num_iterations()),
                             options.max_iterations, mesh.element_count(), segment,
                             "the eigensolver did not converge (" + std::to_string(nev_computed) + " modes, " +
                                 std::to_string(ncv) + " Lanczos vectors)");
  }
  Eigen::MatrixXd phi(n, n_exact + eigs.eigenvectors().cols());
  phi << exact, eigs.eigenvectors();
  for (Eigen::Index k = n_exact; k < phi.cols(); ++k) mass_factor.solve_triangular(phi.col(k));

  struct Computed {
    Mode mode;
    double round_off = 0.0;
    bool exact = false;  // an exact rigid mode: w^2 = 0 by construction
  };
  std::vector<Computed> modes(static_cast<std::size_t>(phi.cols()));
  Eigen::VectorXd Mp, y, d;
  for (std::size_t k = 0; k < modes.size(); ++k) {
    Mode& mode = modes[k].mode;
    const Eigen::Index c = static_cast<Eigen::Index>(k);
    mode.shape = phi.col(c) / std::sqrt(phi.col(c).dot(M * phi.col(c)));
    mode.field = dominant_field(M, mode.shape, field);
    fix_sign(mode.shape, field, mode.field);
    mode.eigenvalue = pencil.rayleigh_quotient(mode.shape, &modes[k].round_off);
    if (static_cast<int>(k) < n_exact) {
      // Its Rayleigh quotient is round-off; a larger one would mean a rigid motion that
      // strains the model, which the element formulation excludes.
      if (!(std::abs(mode.eigenvalue) <= 100.0 * modes[k].round_off + eps * std::abs(result.shift))) {
        throw std::logic_error("modes: a rigid motion is not a zero-energy mode of the element model");
      }
      mode.eigenvalue = 0.0;
      modes[k].round_off = 0.0;
      modes[k].exact = true;
    }
    mode.omega = std::copysign(std::sqrt(std::abs(mode.eigenvalue)), mode.eigenvalue);
    mode.rigid_content = cl.rigid_content(mode.shape);
    // rho = ||phi - (lambda - sigma) H^{-1} M phi||_M with the accurate solver.
    Mp = M * mode.shape;
    op.solve(Mp, y);
    d = mode.shape - (mode.eigenvalue - result.shift) * y;
    mode.residual = std::sqrt(std::max(d.dot(M * d), 0.0));
  }
  std::sort(modes.begin(), modes.end(),
            [](const Computed& a, const Computed& b) { return a.mode.eigenvalue < b.mode.eigenvalue; });
  for (std::size_t k = 0; k < modes.size(); ++k) {
    if (modes[k].exact) continue;
    double gap = std::numeric_limits<double>::infinity();
    if (k > 0) gap = std::min(gap, modes[k].mode.eigenvalue - modes[k - 1].mode.eigenvalue);
    if (k + 1 < modes.size()) gap = std::min(gap, modes[k + 1].mode.eigenvalue - modes[k].mode.eigenvalue);
    modes[k].mode.eigenvalue_error = modes[k].round_off + residual_share(modes[k].mode, result.shift, gap);
  }

  // Every mode's w^2 within 2 accuracy relative (accuracy in w); a w^2 below accuracy |sigma|
  // (a zero mode) within 2 accuracy^2 |sigma|.
  for (const Computed& c : modes) {
    const Mode& m = c.mode;
    if (c.exact) continue;
    const double rel = 0.5 * m.eigenvalue_error / std::max(std::abs(m.eigenvalue), options.accuracy * std::abs(result.shift));
    if (!(rel <= options.accuracy)) {
      const std::string detail = "the mode at w = " + numerics::number_text(m.omega) + " has the residual " +
                                 numerics::number_text(m.residual);
      throw ModalAccuracyError(ModalAccuracyError::Check::residual, rel, options.accuracy, mesh.element_count(),
                               segment, detail);
    }
  }
  // M-orthogonality of every pair, the rigid modes included.
  double worst = 0.0;
  for (std::size_t a = 0; a < modes.size(); ++a) {
    Mp = M * modes[a].mode.shape;
    for (std::size_t b = a + 1; b < modes.size(); ++b) worst = std::max(worst, std::abs(Mp.dot(modes[b].mode.shape)));
  }
  if (!(worst <= options.orthogonality)) {
    throw ModalAccuracyError(ModalAccuracyError::Check::orthogonality, worst, options.orthogonality,
                             mesh.element_count(), segment, "two computed modes are not M-orthogonal");
  }
  std::vector<Mode> out;
  out.reserve(modes.size());
  for (Computed& c : modes) out.push_back(std::move(c.mode));
  classify(out, cl, options, mesh, result);
  return result;
}

ModalResult solve_modes(const SpMat& K, const SpMat& M, const Mesh& mesh, Field field, const ModalOptions& options) {
  const Eigen::Index n = K.rows();
  const int nev = mode_count(field, mesh, options, n);
  const int ncv = std::min<int>(static_cast<int>(n), std::max(2 * nev + 1, nev + 20));
  const Classifier cl(M, mesh, field);

  ModalResult result;
  result.shift = -trial_quotient(M, mesh, field, cl.rb.vectors,
                                 [&](const Eigen::VectorXd& v) { return v.dot(K * v) / v.dot(M * v); });
  CholmodShiftInvert op(K, M);
  for (int attempt = 0;; ++attempt) {
    try {
      op.set_shift(result.shift);
      break;
    } catch (const NotPositiveDefiniteError&) {
      if (attempt >= 20) throw;
      result.shift *= 4.0;
    }
  }
  Spectra::SparseSymMatProd<double> bop(M);
  Spectra::SymGEigsShiftSolver<CholmodShiftInvert, Spectra::SparseSymMatProd<double>,
                               Spectra::GEigsMode::ShiftInvert>
      eigs(op, bop, nev, ncv, result.shift);
  eigs.init();
  eigs.compute(Spectra::SortRule::LargestMagn, options.max_iterations, options.tolerance,
               Spectra::SortRule::SmallestAlge);
  if (eigs.info() != Spectra::CompInfo::Successful) {
    throw ModalAccuracyError(ModalAccuracyError::Check::convergence, static_cast<double>(eigs.num_iterations()),
                             options.max_iterations, mesh.element_count(), finest_segment(mesh),
                             "the eigensolver did not converge");
  }
  const Eigen::VectorXd lambda = eigs.eigenvalues();
  const Eigen::MatrixXd phi = eigs.eigenvectors();
  std::vector<Mode> modes;
  for (Eigen::Index k = 0; k < lambda.size(); ++k) {
    Mode mode;
    mode.eigenvalue = lambda(k);
    mode.omega = std::copysign(std::sqrt(std::abs(lambda(k))), lambda(k));
    mode.shape = phi.col(k) / std::sqrt(phi.col(k).dot(M * phi.col(k)));
    mode.field = dominant_field(M, mode.shape, field);
    fix_sign(mode.shape, field, mode.field);
    mode.rigid_content = cl.rigid_content(mode.shape);
    const Eigen::VectorXd Mp = M * mode.shape;
    Eigen::VectorXd y(n);
    op.perform_op(Mp.data(), y.data());
    const Eigen::VectorXd d = mode.shape - (mode.eigenvalue - result.shift) * y;
    mode.residual = std::sqrt(std::max(d.dot(M * d), 0.0));
    mode.eigenvalue_error = (mode.eigenvalue - result.shift) * mode.residual;
    modes.push_back(std::move(mode));
  }
  classify(modes, cl, options, mesh, result);
  return result;
}

ModalResult solve_modes_general(const SpMat& K, const SpMat& M, const Mesh& mesh, Field field,
                                const ModalOptions& options) {
  const Eigen::Index n = K.rows();
  if (n > max_dense_modal_size) {
    throw numerics::ParameterError("dofs", static_cast<double>(n),
                                   "the dense non-symmetric eigen-solve takes at most " +
                                       std::to_string(max_dense_modal_size) + " dofs; use fewer elements");
  }
  const Classifier cl(M, mesh, field);
  const Eigen::MatrixXd Md(M), Kd(K);
  const Eigen::LLT<Eigen::MatrixXd> llt(Md);
  if (llt.info() != Eigen::Success) throw std::invalid_argument("solve_modes_general: M not positive definite");
  const double eps = std::numeric_limits<double>::epsilon();
  // A = L^-1 K L^-T: the similarity keeps the eigenvalues of the pencil (K, M).
  Eigen::MatrixXd A = llt.matrixL().solve(Kd);
  A = llt.matrixL().solve(A.transpose()).transpose();

  // Is the rigid subspace invariant, K R = M R X? Then the rigid eigenvalues are those of the
  // 2 x 2 (or 1 x 1) X exactly, and the flexible ones those of A on the orthogonal complement
  // of L^T R (A is block triangular in that basis). Follower end loads make it so, with X a
  // Jordan block at zero (docs/flow_terms.md Sec. 6): deflating it keeps its round-off, of
  // order sqrt(eps ||A||) in a dense solve of the whole, out of every eigenvalue.
  const Eigen::MatrixXd& R = cl.rb.vectors;
  Eigen::MatrixXd KR = Kd * R;
  // A translation is a zero-energy motion of every stiffness here (K_EI, K_G and K_F act on
  // slopes and curvatures), so its K R column is zero; what the product gives is round-off of
  // order eps ||K_EI||, which a defective X would raise to its square root (about 0.3 rad/s on
  // the paper deck) in the rigid eigenvalues.
  for (Eigen::Index c = 0; c < R.cols(); ++c) {
    const bool translation = (R.col(c).array() == 0.0 || R.col(c).array() == 1.0).all();
    if (translation) KR.col(c).setZero();
  }
  const Eigen::MatrixXd X = cl.G.solve(R.transpose() * KR);
  const double floor = 1e3 * eps * Kd.norm() * R.norm();
  const bool invariant = (KR - cl.MR * X).norm() <= std::max(1e-8 * KR.norm(), floor);

  std::vector<Mode> modes;
  auto add_mode = [&](double eigenvalue, double imag, const Eigen::VectorXd& phi, double error) {
    Mode mode;
    mode.eigenvalue = eigenvalue;
    mode.omega = std::copysign(std::sqrt(std::abs(eigenvalue)), eigenvalue);
    mode.shape = phi / std::sqrt(phi.dot(M * phi));
    mode.field = dominant_field(M, mode.shape, field);
    fix_sign(mode.shape, field, mode.field);
    mode.rigid_content = cl.rigid_content(mode.shape);
    const Eigen::VectorXd Kp = K * mode.shape, Mp = M * mode.shape;
    const double denom = Kp.norm() + std::abs(mode.eigenvalue) * Mp.norm();
    mode.residual = denom > 0.0 ? (Kp - mode.eigenvalue * Mp).norm() / denom : 0.0;
    mode.eigenvalue_error = std::abs(imag) + error;
    modes.push_back(std::move(mode));
  };
  const int keep = options.count + static_cast<int>(R.cols()) + 4;
  auto add_sorted = [&](const Eigen::MatrixXd& B, const Eigen::MatrixXd& basis, int limit) {
    const Eigen::EigenSolver<Eigen::MatrixXd> es(B);
    if (es.info() != Eigen::Success) {
      throw ModalAccuracyError(ModalAccuracyError::Check::convergence, 0.0, 0.0, mesh.element_count(),
                               finest_segment(mesh), "the dense eigensolver did not converge");
    }
    const Eigen::VectorXcd lambda = es.eigenvalues();
    std::vector<Eigen::Index> order(static_cast<std::size_t>(lambda.size()));
    std::iota(order.begin(), order.end(), Eigen::Index{0});
    std::sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) { return lambda(a).real() < lambda(b).real(); });
    const double backward = eps * static_cast<double>(B.rows()) * B.norm();
    for (std::size_t k = 0; k < order.size() && static_cast<int>(k) < limit; ++k) {
      const Eigen::Index j = order[k];
      const Eigen::VectorXd z = basis * es.eigenvectors().col(j).real();
      add_mode(lambda(j).real(), lambda(j).imag(), llt.matrixU().solve(z), backward);
    }
  };
  if (invariant) {
    // The rigid eigenvalues from X; the shapes are the rigid motions themselves (a defective
    // X has one eigenvector: the other is its Jordan partner, the rotation).
    const Eigen::EigenSolver<Eigen::MatrixXd> ex(X, false);
    Eigen::MatrixXd Rm = R;  // M-orthogonal rigid shapes: the rotation about the centre of mass
    for (Eigen::Index c = 1; c < Rm.cols(); ++c)
      for (Eigen::Index b = 0; b < c; ++b) Rm.col(c) -= (Rm.col(b).dot(Md * Rm.col(c)) / Rm.col(b).dot(Md * Rm.col(b))) * Rm.col(b);
    std::vector<double> rigid_values;
    for (Eigen::Index k = 0; k < ex.eigenvalues().size(); ++k) rigid_values.push_back(ex.eigenvalues()(k).real());
    std::sort(rigid_values.begin(), rigid_values.end(), [](double a, double b) { return std::abs(a) < std::abs(b); });
    // A rigid eigenvalue of X is exact but for the round-off of K on the rigid motions, which
    // is all there is in it when it should be zero: its error is taken as its size.
    for (Eigen::Index c = 0; c < Rm.cols(); ++c) {
      const double value = rigid_values[static_cast<std::size_t>(c)];
      add_mode(value, 0.0, Rm.col(c), std::abs(value));
    }
    // An orthonormal basis Q_W of the complement of L^T R, from a full QR.
    const Eigen::MatrixXd ZR = llt.matrixU() * R;
    const Eigen::HouseholderQR<Eigen::MatrixXd> qr(ZR);
    const Eigen::MatrixXd Q = qr.householderQ();
    const Eigen::MatrixXd QW = Q.rightCols(n - R.cols());
    add_sorted(QW.transpose() * A * QW, QW, keep);
  } else {
    add_sorted(A, Eigen::MatrixXd::Identity(n, n), keep);
  }
  ModalResult result;
  std::stable_sort(modes.begin(), modes.end(), [](const Mode& a, const Mode& b) { return a.eigenvalue < b.eigenvalue; });
  classify(modes, cl, options, mesh, result);
  return result;
}

}  // namespace vmbeam::fem
