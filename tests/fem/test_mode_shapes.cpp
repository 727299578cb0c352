// The sign convention of mode shapes: the same shape at every mesh (y(+L/2) > 0).
#include <gtest/gtest.h>

#include <memory>

#include "fem/modal_analysis.h"
#include "fem/quasi_static_force.h"
#include "fem_test_support.h"

using namespace vmbeam::fem;

namespace {

constexpr double L = 2.0, EA = 3.0, EI = 0.7, m = 1.5;

struct Modes {
  ModalResult axial, lateral, prestressed;
};

Modes modes_at(int n) {
  const Body body = test_support::uniform_body(L, n, EA, EI, m);
  Modes out;
  ModalOptions opt;
  opt.count = 3;
  StructuralMatrices ax(body, Field::axial, MassScheme::consistent, 4);
  SparseMatrix Ma = ax.assembler().zero_matrix();
  ax.fill_mass(0.0, Ma);
  out.axial = solve_modes(ax, Ma, 0.0, {}, opt);
  StructuralMatrices lat(body, Field::lateral, MassScheme::consistent, 4);
  SparseMatrix Ml = lat.assembler().zero_matrix();
  lat.fill_mass(0.0, Ml);
  out.lateral = solve_modes(lat, Ml, 0.0, {}, opt);
  std::vector<double> P(lat.quadrature_x().size());
  EndForces ends;
  ends.forward = 8.0;
  ends.nozzle = 2.0;
  quasi_static_axial_force(body, 0.0, ends, lat.quadrature_x(), P);
  out.prestressed = solve_modes(lat, Ml, 0.0, P, opt);
  return out;
}

}  // namespace

// At 100, 200, 400 and 1001 elements every mode has its forward-end displacement positive, and
// the end values (unit generalized mass) agree across the meshes to the discretization error
// (1e-6): so a shape, and a deck's initial.lateral_mode, does not flip with the mesh. The
// free-free beam's symmetric modes (1, 3) have y(-L/2) = y(+L/2), the antisymmetric one
// y(-L/2) = -y(+L/2).
TEST(ModeShapes, SignDoesNotChangeWithTheMesh) {
  std::vector<double> ref_lateral, ref_axial;
  for (int n : {100, 200, 400, 1001}) {
    const Modes r = modes_at(n);
    const int last = n;  // last node
    std::vector<double> lat, ax;
    for (int k = 0; k < 3; ++k) {
      const Eigen::VectorXd& y = r.lateral.flexible[k].shape;
      EXPECT_GT(y[2 * last], 0.0) << "bending mode " << k + 1 << " at " << n;
      EXPECT_NEAR(y[0], (k % 2 == 0 ? 1.0 : -1.0) * y[2 * last], 1e-9 * std::abs(y[2 * last]));
      EXPECT_GT(r.prestressed.flexible[k].shape[2 * last], 0.0) << "prestressed mode " << k + 1 << " at " << n;
      EXPECT_GT(r.axial.flexible[k].shape[last], 0.0) << "axial mode " << k + 1 << " at " << n;
      lat.push_back(y[2 * last]);
      ax.push_back(r.axial.flexible[k].shape[last]);
    }
    // The rigid modes too: the translation and the (pseudo-)rotation y = x.
    for (const Mode& rm : r.prestressed.rigid) EXPECT_GT(rm.shape[2 * last], 0.0);
    if (ref_lateral.empty()) {
      ref_lateral = lat;
      ref_axial = ax;
    }
    for (int k = 0; k < 3; ++k) {
      EXPECT_NEAR(lat[k], ref_lateral[k], 1e-6 * std::abs(ref_lateral[k])) << "mode " << k + 1 << " at " << n;
      EXPECT_NEAR(ax[k], ref_axial[k], 1e-3 * std::abs(ref_axial[k])) << "axial mode " << k + 1 << " at " << n;
    }
  }
}
