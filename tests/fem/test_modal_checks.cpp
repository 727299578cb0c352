// Unit tests of the accurate modal path: banded QR, square-root pencil, shift-invert operators,
// and the checks that refuse what cannot be computed.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <memory>
#include <optional>

#include "fem/banded_qr.h"
#include "fem/cholmod_shift_invert.h"
#include "fem/modal_analysis.h"
#include "fem/quasi_static_force.h"
#include "fem/square_root_pencil.h"
#include "fem/square_root_shift_invert.h"
#include "fem_test_support.h"

using namespace vmbeam::fem;

namespace {

// The rows of one kind as a dense matrix.
Eigen::MatrixXd rows_of(const SquareRootPencil& pencil, unsigned kinds) {
  std::vector<Eigen::RowVectorXd> rows;
  pencil.for_each_row(
      [&](RowKind, int first, std::span<const double> v) {
        Eigen::RowVectorXd r = Eigen::RowVectorXd::Zero(pencil.size());
        for (std::size_t a = 0; a < v.size(); ++a) r[first + static_cast<int>(a)] = v[a];
        rows.push_back(r);
      },
      kinds);
  Eigen::MatrixXd X(static_cast<Eigen::Index>(rows.size()), pencil.size());
  for (std::size_t i = 0; i < rows.size(); ++i) X.row(static_cast<Eigen::Index>(i)) = rows[i];
  return X;
}

// Two segments, a cubic grain on the first, point masses with rotary inertia, an irregular mesh.
Body mixed_body() {
  Section a{2.0e3, 1.5, 0.8, 0.1}, b{1.0e3, 1.0, 0.5, 0.05};
  auto g1 = std::make_shared<test_support::PolynomialGrain>(std::vector<double>{2.0, 0.1, 0.02, 0.001});
  auto g2 = std::make_shared<UniformGrain>(1.2, 0.0);
  return Body(make_mesh({{6.0, 7, 2.5}, {4.0, 5, 1.0}}), {a, b}, {g1, g2},
              {{0.7, 0.3, 5.0}, {0.2, 0.0, -1.3}});
}

double rel_diff(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) { return (a - b).norm() / b.norm(); }

}  // namespace

// R^T R = A^T A for a random banded A given row by row (1e-14 relative), and the solve with
// R^T R matches a dense solve.
TEST(BandedQR, FactorsATransposeA) {
  const int n = 9, w = 3;
  BandedQR qr(n, w);
  Eigen::MatrixXd A = Eigen::MatrixXd::Zero(30, n);
  int row = 0;
  for (int first = 0; first < n && row < 30; ++first) {
    for (int rep = 0; rep < 3 && row < 30; ++rep, ++row) {
      const int width = std::min(w, n - first);
      Eigen::VectorXd v = Eigen::VectorXd::Random(width);
      A.block(row, first, 1, width) = v.transpose();
      qr.add_row(first, std::span<const double>(v.data(), width));
    }
  }
  Eigen::MatrixXd R = Eigen::MatrixXd::Zero(n, n);
  for (int i = 0; i < n; ++i)
    for (int j = i; j < std::min(n, i + w); ++j) R(i, j) = qr.r(i, j);
  const Eigen::MatrixXd AtA = A.transpose() * A;
  EXPECT_LT(rel_diff(R.transpose() * R, AtA), 1e-14);
  Eigen::VectorXd b = Eigen::VectorXd::Random(n), x = b;
  qr.solve(x);
  EXPECT_LT((x - AtA.ldlt().solve(b)).norm() / x.norm(), 1e-12);
  EXPECT_THROW(qr.add_row(0, std::span<const double>(b.data(), 2)), std::logic_error);  // out of order
}

// S^T S = K, T^T T - C^T C = K_G(P) and Q^T Q = M as assembled by StructuralMatrices, for each
// field, consistent and lumped, with a non-uniform grain, two sections and point masses.
TEST(SquareRootPencil, SumsOfSquaresReproduceTheAssembledMatrices) {
  const Body body = mixed_body();
  for (Field field : {Field::axial, Field::lateral, Field::frame}) {
    for (MassScheme scheme : {MassScheme::consistent, MassScheme::lumped}) {
      StructuralMatrices sm(body, field, scheme, 5);
      SparseMatrix M = sm.assembler().zero_matrix(), KG = sm.assembler().zero_matrix();
      sm.fill_mass(0.0, M);
      // A force of both signs along the body.
      std::vector<double> P(sm.quadrature_x().size());
      for (std::size_t q = 0; q < P.size(); ++q) P[q] = 3.0 * sm.quadrature_x()[q] - 2.0;
      sm.fill_geometric(P, KG);
      const SquareRootPencil pencil(sm, 0.0, P, M);
      const Eigen::MatrixXd S = rows_of(pencil, SquareRootPencil::bit(RowKind::stiffness));
      const Eigen::MatrixXd Tt = rows_of(pencil, SquareRootPencil::bit(RowKind::tension));
      const Eigen::MatrixXd C = rows_of(pencil, SquareRootPencil::bit(RowKind::compression));
      const Eigen::MatrixXd Q = rows_of(pencil, SquareRootPencil::bit(RowKind::mass));
      EXPECT_LT(rel_diff(S.transpose() * S, Eigen::MatrixXd(sm.stiffness())), 1e-14);
      EXPECT_LT(rel_diff(Q.transpose() * Q, Eigen::MatrixXd(M)), 1e-14);
      if (has_lateral(field)) {
        EXPECT_LT(rel_diff(Tt.transpose() * Tt - C.transpose() * C, Eigen::MatrixXd(KG)), 1e-13);
        EXPECT_TRUE(pencil.has_compression());
      }
      // The Rayleigh quotient of the rows equals that of the assembled matrices.
      const Eigen::VectorXd x = Eigen::VectorXd::Random(sm.size());
      const Eigen::MatrixXd K = Eigen::MatrixXd(sm.stiffness()) + (has_lateral(field) ? Eigen::MatrixXd(KG) : Eigen::MatrixXd::Zero(sm.size(), sm.size()));
      EXPECT_NEAR(pencil.rayleigh_quotient(x), x.dot(K * x) / x.dot(M * x),
                  1e-12 * std::abs(x.dot(K * x) / x.dot(M * x)));
    }
  }
}

// A simplicial LDL^T "succeeds" on a negative definite matrix: K - 2.5 M with K = diag(-1.5,
// -0.5, 0.5), M = I is diag(-4, -3, -2), which the operator used to accept. Its pivots are read.
TEST(CholmodShiftInvert, RefusesANonPositivePivot) {
  SparseMatrix K(3, 3), M(3, 3);
  const double k[3] = {-1.5, -0.5, 0.5};
  for (int i = 0; i < 3; ++i) {
    K.insert(i, i) = k[i];
    M.insert(i, i) = 1.0;
  }
  K.makeCompressed();
  M.makeCompressed();
  CholmodShiftInvert op(K, M);
  try {
    op.set_shift(2.5);
    ADD_FAILURE() << "a negative definite K - sigma M was accepted";
  } catch (const NotPositiveDefiniteError& e) {
    EXPECT_EQ(e.sigma(), 2.5);
  }
  // Only one pivot negative: sigma = 0 gives diag(-1.5, -0.5, 0.5).
  EXPECT_THROW(op.set_shift(0.0), NotPositiveDefiniteError);
  // A shift below the spectrum is accepted and inverts exactly.
  op.set_shift(-2.0);
  const double x[3] = {1.0, 2.0, 3.0};
  double y[3];
  op.perform_op(x, y);
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(y[i], x[i] / (k[i] + 2.0), 1e-15);
}

// Under compression the square-root operator bounds the compressive share nu and solves
// K + K_G - sigma M by CG to the dense solution; a shift too close to the buckled spectrum is
// refused with ShiftError, and a non-negative one with invalid_argument.
TEST(SquareRootShiftInvert, CompressionIsSolvedOrRefused) {
  const double L = 2.0, EA = 3.0, EI = 0.7, m = 1.5;
  const Body body = test_support::uniform_body(L, 12, EA, EI, m);
  StructuralMatrices sm(body, Field::lateral, MassScheme::consistent, 5);
  SparseMatrix M = sm.assembler().zero_matrix(), KG = sm.assembler().zero_matrix();
  sm.fill_mass(0.0, M);
  // A uniform compression of twice the free-free first-mode's EI k^2.
  const double P0 = -2.0 * EI * std::pow(4.73 / L, 2);
  std::vector<double> P(sm.quadrature_x().size(), P0);
  sm.fill_geometric(P, KG);
  const SquareRootPencil pencil(sm, 0.0, P, M);
  SquareRootShiftInvert op(pencil);
  EXPECT_THROW(op.set_shift(0.0), std::invalid_argument);
  EXPECT_THROW(op.set_shift(-1e-3), ShiftError);
  const double sigma = -1e3;
  op.set_shift(sigma);
  EXPECT_GT(op.compression_ratio(), 0.0);
  EXPECT_LE(op.compression_ratio(), 0.5);
  const Eigen::MatrixXd H = Eigen::MatrixXd(sm.stiffness()) + Eigen::MatrixXd(KG) - sigma * Eigen::MatrixXd(M);
  const Eigen::VectorXd b = Eigen::VectorXd::Random(sm.size());
  Eigen::VectorXd x;
  op.solve(b, x);
  EXPECT_LT((x - H.ldlt().solve(b)).norm() / x.norm(), 1e-11);
  EXPECT_GT(op.pcg_iterations(), 0);
}

// The a-priori estimate refuses a mesh whose short elements make the element eigenvalues too
// large against the lowest for double precision, before any factorization, naming the element
// count and the segment of the short elements (graded 1000:1 over 60000 elements, the end
// elements 1e-7 of the segment).
TEST(ModalAccuracy, APrioriEstimateRefusesTooFineAMesh) {
  Section coarse{30e6, 7.53, 92.79, 0.0}, fine = coarse;
  const Body body(make_mesh({{50.0, 20, 1.0}, {50.0, 60000, 1000.0}}), {coarse, fine},
                  {std::make_shared<UniformGrain>(0.011, 0.0), std::make_shared<UniformGrain>(0.011, 0.0)}, {});
  StructuralMatrices sm(body, Field::lateral, MassScheme::consistent, 5);
  SparseMatrix M = sm.assembler().zero_matrix();
  sm.fill_mass(0.0, M);
  ModalOptions opt;
  opt.count = 3;
  try {
    solve_modes(sm, M, 0.0, {}, opt);
    ADD_FAILURE() << "a mesh beyond double precision was solved";
  } catch (const ModalAccuracyError& e) {
    EXPECT_EQ(e.check(), ModalAccuracyError::Check::a_priori);
    EXPECT_GT(e.estimate(), opt.accuracy);
    EXPECT_EQ(e.limit(), opt.accuracy);
    EXPECT_EQ(e.elements(), 60020);
    EXPECT_EQ(e.segment(), 1);
  }
  EXPECT_THROW(check_modal_accuracy(sm, M, 0.0, {}, opt), ModalAccuracyError);
}

// Every computed mode is checked in the program: an accuracy that no mode meets fails the
// residual check, a zero orthogonality tolerance the orthogonality check, and a rigid
// threshold above 1 the rigid count.
TEST(ModalAccuracy, EachModeIsCheckedBeforeItIsReported) {
  const Body body = test_support::uniform_body(2.0, 40, 3.0, 0.7, 1.5);
  StructuralMatrices sm(body, Field::lateral, MassScheme::consistent, 5);
  SparseMatrix M = sm.assembler().zero_matrix();
  sm.fill_mass(0.0, M);
  std::vector<double> P(sm.quadrature_x().size());
  EndForces ends;
  ends.forward = 8.0;
  ends.nozzle = 2.0;
  quasi_static_axial_force(body, 0.0, ends, sm.quadrature_x(), P);
  auto check_of = [&](const ModalOptions& opt) -> std::optional<ModalAccuracyError::Check> {
    try {
      solve_modes(sm, M, 0.0, P, opt);
    } catch (const ModalAccuracyError& e) {
      EXPECT_EQ(e.elements(), 40);
      return e.check();
    }
    return std::nullopt;
  };
  ModalOptions opt;
  opt.count = 3;
  const ModalResult ok = solve_modes(sm, M, 0.0, P, opt);
  for (const Mode& m : ok.flexible) {
    EXPECT_LT(m.residual, 1e-9);
    EXPECT_LT(0.5 * m.eigenvalue_error / m.eigenvalue, 1e-12);
  }
  ModalOptions strict = opt;
  strict.accuracy = 1e-30;
  strict.a_priori = false;
  EXPECT_EQ(check_of(strict), ModalAccuracyError::Check::residual);
  ModalOptions orthogonal = opt;
  orthogonal.orthogonality = 0.0;
  EXPECT_EQ(check_of(orthogonal), ModalAccuracyError::Check::orthogonality);
  ModalOptions rigid = opt;
  rigid.rigid_threshold = 1.01;
  EXPECT_EQ(check_of(rigid), ModalAccuracyError::Check::rigid_count);
}

// The assembled (CHOLMOD) path and the square-root path agree on a small, well-conditioned
// model (1e-10), prestressed.
TEST(ModalAccuracy, AssembledAndSquareRootPathsAgreeOnASmallModel) {
  const Body body = test_support::uniform_body(2.0, 20, 3.0, 50.0, 1.5);
  StructuralMatrices sm(body, Field::lateral, MassScheme::consistent, 4);
  SparseMatrix M = sm.assembler().zero_matrix(), KG = sm.assembler().zero_matrix();
  sm.fill_mass(0.0, M);
  std::vector<double> P(sm.quadrature_x().size());
  EndForces ends;
  ends.forward = 8.0;
  ends.nozzle = 2.0;
  quasi_static_axial_force(body, 0.0, ends, sm.quadrature_x(), P);
  sm.fill_geometric(P, KG);
  const SparseMatrix K = sm.stiffness() + KG;
  ModalOptions opt;
  opt.count = 3;
  const ModalResult a = solve_modes(K, M, body.mesh(), Field::lateral, opt);
  const ModalResult b = solve_modes(sm, M, 0.0, P, opt);
  ASSERT_EQ(a.flexible.size(), b.flexible.size());
  for (std::size_t k = 0; k < a.flexible.size(); ++k)
    EXPECT_NEAR(a.flexible[k].omega, b.flexible[k].omega, 1e-10 * b.flexible[k].omega);
  EXPECT_NEAR(a.rigid[1].omega, b.rigid[1].omega, 1e-10 * b.rigid[1].omega);
}
