// The separable refill of M(t), dM/dt and the rigid projection (fem::StructuralMatrices,
// dyn::FieldSystem): a grain m_prop(x, t) = p(x) s(t) is refilled from precomputed matrices,
// with no evaluation of m_prop per step, and agrees with the quadrature refill of the same
// m(x, t) given as a table grain (which takes the quadrature path).
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "dynamics/axial_system.h"
#include "dynamics/lateral_system.h"
#include "dynamics/rocket_loads.h"
#include "fem/structural_matrices.h"
#include "fem/table_grain.h"
#include "fem/tapered_grain.h"
#include "fluid/flow_model.h"

using namespace vmbeam;

namespace {

constexpr double kL = 100.0;
constexpr double kAft = 0.014, kFwd = 0.006, kBurnout = 2.5;

// A tapered grain burning out everywhere at t_b that counts its evaluations of m_prop and
// its rate (one thread: a plain counter).
class CountingTaperedGrain final : public fem::Grain {
 public:
  CountingTaperedGrain() : g_(-0.5 * kL, 0.5 * kL, kAft, kFwd, kBurnout, kBurnout) {}
  double mass(double x, double t) const override {
    ++calls;
    return g_.mass(x, t);
  }
  double rate(double x, double t) const override {
    ++calls;
    return g_.rate(x, t);
  }
  double burnout_time() const override { return g_.burnout_time(); }
  bool separable_in_time() const override { return g_.separable_in_time(); }
  double mass_profile(double x) const override { return g_.mass_profile(x); }
  double time_factor(double t) const override { return g_.time_factor(t); }
  double time_factor_rate(double t) const override { return g_.time_factor_rate(t); }
  mutable long calls = 0;

 private:
  fem::TaperedGrain g_;
};

// The same m_prop(x, t) = m0(x) (1 - t / t_b) as a table: two rows, bilinear in between.
std::shared_ptr<const fem::Grain> table_twin() {
  return std::make_shared<fem::TableGrain>(std::vector<double>{-0.5 * kL, 0.5 * kL},
                                           std::vector<double>{0.0, kBurnout},
                                           std::vector<std::vector<double>>{{kAft, kFwd}, {0.0, 0.0}},
                                           -0.5 * kL, 0.5 * kL);
}

fem::Body body(std::shared_ptr<const fem::Grain> g, double case_mass, int elements = 40) {
  fem::Section s;
  s.E = 30.0e6;
  s.area = 7.53;
  s.I = 92.79;
  s.case_mass = case_mass;
  return fem::Body(fem::make_mesh({{kL, elements, 1.0}}), {s}, {std::move(g)}, {{0.2, 1.5, 31.0}});
}

double max_abs_difference(const fem::SparseMatrix& a, const fem::SparseMatrix& b, double& scale) {
  double d = 0.0;
  scale = 0.0;
  for (Eigen::Index i = 0; i < a.nonZeros(); ++i) {
    d = std::max(d, std::abs(a.valuePtr()[i] - b.valuePtr()[i]));
    scale = std::max(scale, std::abs(b.valuePtr()[i]));
  }
  return d;
}

TEST(SeparableMass, TaperedGrainWithOneBurnoutIsSeparable) {
  EXPECT_TRUE(fem::TaperedGrain(-50, 50, kAft, kFwd, kBurnout, kBurnout).separable_in_time());
  EXPECT_FALSE(fem::TaperedGrain(-50, 50, kAft, kFwd, 2.5, 3.0).separable_in_time());
  EXPECT_FALSE(table_twin()->separable_in_time());
  // A case mass under a scheme that is not linear in m is not a scaled profile: quadrature.
  EXPECT_FALSE(fem::StructuralMatrices(body(std::make_shared<CountingTaperedGrain>(), 0.002), fem::Field::axial,
                                       fem::MassScheme::lumped, 5)
                   .mass_is_separable());
  EXPECT_TRUE(fem::StructuralMatrices(body(std::make_shared<CountingTaperedGrain>(), 0.0), fem::Field::axial,
                                      fem::MassScheme::lumped, 5)
                  .mass_is_separable());
}

// M(t) and dM/dt of every field and scheme: no evaluation of m_prop per refill, and the
// values of the quadrature refill of the table twin to 1e-13 of the largest entry (both
// integrate a polynomial exactly; only round-off differs).
TEST(SeparableMass, RefillNeedsNoQuadratureAndAgreesWithIt) {
  const struct {
    fem::MassScheme scheme;
    double case_mass;
  } cases[] = {{fem::MassScheme::consistent, 0.002}, {fem::MassScheme::blended, 0.002},
               {fem::MassScheme::lumped, 0.0},       {fem::MassScheme::centroid, 0.0},
               {fem::MassScheme::consistent, 0.0}};
  for (const auto& c : cases) {
    for (fem::Field f : {fem::Field::axial, fem::Field::lateral, fem::Field::frame}) {
      auto grain = std::make_shared<CountingTaperedGrain>();
      const fem::Body fast_body = body(grain, c.case_mass), slow_body = body(table_twin(), c.case_mass);
      fem::StructuralMatrices fast(fast_body, f, c.scheme, 5), slow(slow_body, f, c.scheme, 5);
      ASSERT_TRUE(fast.mass_is_separable());
      ASSERT_FALSE(slow.mass_is_separable());
      fem::SparseMatrix M = fast.assembler().zero_matrix(), Mr = M, S = M, Sr = M;
      for (double t : {0.0, 0.37, 1.9, 2.49, 2.6}) {
        grain->calls = 0;
        fast.fill_mass(t, M);
        fast.fill_mass_rate(t, Mr);
        EXPECT_EQ(grain->calls, 0) << "t = " << t;
        slow.fill_mass(t, S);
        slow.fill_mass_rate(t, Sr);
        double scale = 0.0;
        const double dm = max_abs_difference(M, S, scale);
        EXPECT_LE(dm, 1e-13 * scale) << "mass, t = " << t;
        const double dr = max_abs_difference(Mr, Sr, scale);
        EXPECT_LE(dr, 1e-13 * scale) << "mass rate, t = " << t;
      }
    }
  }
}

fluid::FlowModel flow() {
  fluid::FlowModel f;
  f.pressure = std::make_shared<fluid::ConstantPressure>(2000.0);
  f.nozzle = {36.4, 18.2};
  f.thrust_model = fluid::NozzleCoefficient{0.236};
  f.gimbal.angle = 0.02;
  f.validate();
  return f;
}

// The rigid projection from the combined products: the axial total mass R^T M R against the
// hand integral, M(t) = L (m_case + (m_aft + m_fwd) / 2 (1 - t / t_b)) + the point mass, and
// the lateral relieved force against the one of the table twin (quadrature path).
TEST(SeparableMass, RigidProjectionFromPrecomputedProducts) {
  const double m_case = 0.002;
  const fem::Body fast_body = body(std::make_shared<CountingTaperedGrain>(), m_case, 100);
  const fem::Body slow_body = body(table_twin(), m_case, 100);
  const dyn::RocketLoads fast_loads(fast_body, flow()), slow_loads(slow_body, flow());
  dyn::AxialSystem axial(fast_body, fem::MassScheme::consistent, 5, fast_loads, false);
  dyn::LateralForceModel quasi_static;
  quasi_static.dynamic = false;
  dyn::LateralSystem lateral(fast_body, fem::MassScheme::consistent, 5, fast_loads, quasi_static, false);
  dyn::LateralSystem lateral_slow(slow_body, fem::MassScheme::consistent, 5, slow_loads, quasi_static, false);
  for (double t : {0.0, 1.1, 2.4}) {
    axial.update(t);
    const double exact = kL * (m_case + 0.5 * (kAft + kFwd) * (1.0 - t / kBurnout)) + 0.2;
    EXPECT_NEAR(axial.total_mass(), exact, 1e-13 * exact) << "t = " << t;
    lateral.update(t);
    lateral_slow.update(t);
    const double scale = lateral_slow.force().cwiseAbs().maxCoeff();
    ASSERT_GT(scale, 0.0);
    EXPECT_LE((lateral.force() - lateral_slow.force()).cwiseAbs().maxCoeff(), 1e-12 * scale) << "t = " << t;
  }
}

}  // namespace
