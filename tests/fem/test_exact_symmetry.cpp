// The assembled matrices of both fields are symmetric to the last bit, which lets the effective
// solver's symmetry check settle in its exact-equality pass.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "fem/body.h"
#include "fem/grain.h"
#include "fem/mesh.h"
#include "fem/structural_matrices.h"

namespace vmbeam::fem {
namespace {

// Mirrored entries whose values differ in any bit.
int unequal_mirror_pairs(const SparseMatrix& A) {
  const SparseMatrix T = A.transpose();
  int count = 0;
  for (int j = 0; j < A.outerSize(); ++j) {
    for (SparseMatrix::InnerIterator it(A, j); it; ++it) {
      if (it.value() != T.coeff(it.row(), it.col())) ++count;
    }
  }
  return count;
}

// The paper's body at 37 elements of graded length: M(t), K_EI, K_G(P_e) alone and K_EI + K_G(P_e)
// (added to K_EI, and in the lateral one-pass refill) for an axial force that differs from element
// to element.
TEST(FemExactSymmetry, MassStiffnessAndGeometricStiffnessMirrorExactly) {
  Section s;
  s.E = 30e6;
  s.area = 7.53;
  s.I = 92.79;
  const Body body(make_mesh({{100.0, 37, 1.3}}), {s}, {std::make_shared<UniformGrain>(0.011, 0.004)}, {});
  for (Field field : {Field::axial, Field::lateral}) {
    StructuralMatrices sm(body, field, MassScheme::consistent, 5);
    SparseMatrix M = sm.assembler().zero_matrix();
    sm.fill_mass(0.37, M);
    SparseMatrix K = sm.stiffness();
    std::vector<double> P(37);
    for (int e = 0; e < 37; ++e) P[e] = -1.0e5 * (1.0 + 0.1 * e) / 3.0;
    sm.add_geometric_per_element(P, K);
    SparseMatrix G = sm.assembler().zero_matrix();
    sm.add_geometric_per_element(P, G);
    EXPECT_EQ(unequal_mirror_pairs(G), 0);
    EXPECT_EQ(unequal_mirror_pairs(M), 0);
    EXPECT_EQ(unequal_mirror_pairs(sm.stiffness()), 0);
    EXPECT_EQ(unequal_mirror_pairs(K), 0);
    if (field == Field::lateral) {
      SparseMatrix one_pass = sm.assembler().zero_matrix();
      sm.stiffness_plus_geometric_per_element(P, one_pass);
      EXPECT_EQ(unequal_mirror_pairs(one_pass), 0);
    }
  }
}

}  // namespace
}  // namespace vmbeam::fem
