// The square-root shift-invert operator refuses an indefinite K + K_G - sigma M (a compressive
// share nu >= 1) whatever bound on nu it is given.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <vector>

#include "fem/square_root_pencil.h"
#include "fem/square_root_shift_invert.h"
#include "fem_test_support.h"
#include "numerics/parameter_error.h"

namespace vmbeam::fem {
namespace {

// A uniform compression of twice the free-free beam's first-mode EI k^2 (k L = 4.730, Blevins
// 1979, Table 8-1) on 12 elements: at sigma = -1e-3 the operator has negative eigenvalues
// (checked densely below), so nu >= 1.
TEST(SquareRootShiftInvert, RefusesAnIndefiniteOperatorAtAnyBound) {
  const double L = 2.0, EA = 3.0, EI = 0.7, m = 1.5;
  const Body body = test_support::uniform_body(L, 12, EA, EI, m);
  StructuralMatrices sm(body, Field::lateral, MassScheme::consistent, 5);
  SparseMatrix M = sm.assembler().zero_matrix(), KG = sm.assembler().zero_matrix();
  sm.fill_mass(0.0, M);
  const double P0 = -2.0 * EI * std::pow(4.73 / L, 2);
  std::vector<double> P(sm.quadrature_x().size(), P0);
  sm.fill_geometric(P, KG);
  const SquareRootPencil pencil(sm, 0.0, P, M);
  const double sigma = -1e-3;
  const Eigen::MatrixXd H = Eigen::MatrixXd(sm.stiffness()) + Eigen::MatrixXd(KG) - sigma * Eigen::MatrixXd(M);
  ASSERT_LT(Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(H).eigenvalues().minCoeff(), 0.0);

  // A bound that would admit nu >= 1 is itself refused.
  EXPECT_THROW(SquareRootShiftInvert(pencil, 1.5), numerics::ParameterError);
  EXPECT_THROW(SquareRootShiftInvert(pencil, 1.0), numerics::ParameterError);
  // At the largest bound allowed the indefinite operator is refused as indefinite.
  SquareRootShiftInvert op(pencil, 0.99);
  try {
    op.set_shift(sigma);
    ADD_FAILURE() << "an indefinite K + K_G - sigma M was accepted";
  } catch (const ShiftError& e) {
    EXPECT_GE(e.ratio(), 1.0);
    EXPECT_EQ(e.sigma(), sigma);
  }
  Eigen::VectorXd x;
  EXPECT_THROW(op.solve(Eigen::VectorXd::Ones(sm.size()), x), std::logic_error);
}

}  // namespace
}  // namespace vmbeam::fem
