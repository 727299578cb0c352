// A field whose mass is a constant matrix scaled in time (one segment, no point masses) hands
// the integrators a(t) M_1 and forms M only when asked: the same doubles as the filled M, and
// the plain M for a mass that is not of that form.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "dynamics/axial_system.h"
#include "dynamics/lateral_system.h"
#include "dynamics/rocket_loads.h"
#include "fem/grain.h"
#include "fem/structural_matrices.h"
#include "fluid/flow_model.h"
#include "tests/support/paper_flow.h"

using namespace vmbeam;

namespace {

fem::Section section(double case_mass) {
  fem::Section s;
  s.E = 30.0e6;
  s.area = 7.53;
  s.I = 92.79;
  s.case_mass = case_mass;
  return s;
}

// Every value of scale * matrix equals the one the field's mass() forms, and equals what
// StructuralMatrices::fill_mass writes at the same time.
void expect_scaled_mass_exact(const dyn::FieldSystem& system, const fem::StructuralMatrices& sm, double t) {
  const dyn::SecondOrderSystem::ScaledMatrix scaled = system.scaled_mass();
  ASSERT_NE(scaled.matrix, &system.mass());
  fem::StructuralMatrices fresh(sm.body(), sm.field(), sm.mass_scheme(), sm.quadrature_points());
  fem::SparseMatrix M = fresh.assembler().zero_matrix();
  fresh.fill_mass(t, M);
  const dyn::SparseMatrix& lazy = system.mass();
  ASSERT_EQ(lazy.nonZeros(), M.nonZeros());
  for (Eigen::Index i = 0; i < M.nonZeros(); ++i) {
    EXPECT_EQ(scaled.scale * scaled.matrix->valuePtr()[i], M.valuePtr()[i]) << i;
    EXPECT_EQ(lazy.valuePtr()[i], M.valuePtr()[i]) << i;
  }
}

TEST(ScaledMass, OneSegmentWithoutPointMassesIsAScaledConstantMatrix) {
  const fem::Body body(fem::make_mesh({{100.0, 23, 1.2}}), {section(0.002)},
                       {std::make_shared<fem::UniformGrain>(0.011, 0.004)}, {});
  const dyn::RocketLoads loads(body, test::paper_flow());
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  dyn::LateralSystem lateral(body, fem::MassScheme::consistent, 5, loads, dyn::LateralForceModel{}, false);
  const Eigen::VectorXd u = Eigen::VectorXd::Zero(axial.size());
  lateral.couple(axial, u);
  EXPECT_TRUE(axial.matrices().mass_is_scaled());
  EXPECT_TRUE(lateral.matrices().mass_is_scaled());
  for (double t : {0.0, 0.37, 1.9}) {
    axial.update(t);
    lateral.update(t);
    expect_scaled_mass_exact(axial, axial.matrices(), t);
    expect_scaled_mass_exact(lateral, lateral.matrices(), t);
    // The total mass 100 (0.002 + 0.011 - 0.004 t) from the scale: exact to round-off.
    EXPECT_NEAR(axial.scaled_mass().scale, 0.002 + 0.011 - 0.004 * t, 1e-15);
  }
}

TEST(ScaledMass, APointMassKeepsThePlainMatrix) {
  const fem::Body body(fem::make_mesh({{100.0, 20, 1.0}}), {section(0.0)},
                       {std::make_shared<fem::UniformGrain>(0.011, 0.004)}, {{0.2, 0.0, 20.0}});
  const dyn::RocketLoads loads(body, test::paper_flow());
  dyn::AxialSystem axial(body, fem::MassScheme::consistent, 5, loads, false);
  EXPECT_FALSE(axial.matrices().mass_is_scaled());
  axial.update(0.5);
  const dyn::SecondOrderSystem::ScaledMatrix scaled = axial.scaled_mass();
  EXPECT_EQ(scaled.scale, 1.0);
  EXPECT_EQ(scaled.matrix, &axial.mass());
}

}  // namespace
