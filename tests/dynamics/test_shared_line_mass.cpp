// The axial and lateral fields refilling M(t) from one shared line-mass sampler
// (fem::LineMassSampler, dyn::FieldSystem): a grain that is not separable in time is
// evaluated once per time for both fields, and the matrices are those each field gets from
// its own sampler.
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "dynamics/axial_system.h"
#include "dynamics/lateral_system.h"
#include "dynamics/rocket_loads.h"
#include "fem/structural_matrices.h"
#include "fem/tapered_grain.h"
#include "fluid/flow_model.h"
#include "tests/support/paper_flow.h"

using namespace vmbeam;

namespace {

constexpr double kL = 100.0;
constexpr int kElements = 100, kPoints = 5;

// The tapered grain with two burnout times (not separable) counting the points at which
// m_prop is evaluated, by mass() or mass_at() (one thread: a plain counter).
class CountingGrain final : public fem::Grain {
 public:
  CountingGrain() : g_(-0.5 * kL, 0.5 * kL, 0.014, 0.006, 2.5, 3.0) {}
  double mass(double x, double t) const override {
    ++points;
    return g_.mass(x, t);
  }
  void mass_at(std::span<const double> x, double t, std::span<double> m) const override {
    points += static_cast<long>(x.size());
    g_.mass_at(x, t, m);
  }
  double rate(double x, double t) const override { return g_.rate(x, t); }
  double burnout_time() const override { return g_.burnout_time(); }
  double next_breakpoint(double x, double t) const override { return g_.next_breakpoint(x, t); }
  mutable long points = 0;

 private:
  fem::TaperedGrain g_;
};

fem::Body body(std::shared_ptr<const fem::Grain> g) {
  fem::Section s;
  s.E = 30.0e6;
  s.area = 7.53;
  s.I = 92.79;
  s.case_mass = 0.002;
  return fem::Body(fem::make_mesh({{kL, kElements, 1.0}}), {s}, {std::move(g)}, {{0.2, 1.5, 31.0}});
}

struct Fields {
  Fields(const fem::Body& b, const dyn::RocketLoads& loads, std::shared_ptr<fem::LineMassSampler> shared)
      : axial(b, fem::MassScheme::consistent, kPoints, loads, false, shared),
        lateral(b, fem::MassScheme::consistent, kPoints, loads, dyn::LateralForceModel{}, false, shared),
        u(Eigen::VectorXd::Zero(axial.size())) {
    lateral.couple(axial, u);
  }
  void update(double t) {
    axial.update(t);
    lateral.update(t);
  }
  dyn::AxialSystem axial;
  dyn::LateralSystem lateral;
  Eigen::VectorXd u;
};

}  // namespace

// With one sampler for both fields, the grain is evaluated at the 5 n Gauss points once per
// time (the elements cut by the burnout point add their pieces' 5 points each, per field);
// with a sampler each, twice. Counts: exact.
TEST(SharedLineMass, GrainEvaluatedOncePerTimeForBothFields) {
  auto grain = std::make_shared<CountingGrain>();
  const fem::Body b = body(grain);
  const dyn::RocketLoads loads(b, test::paper_flow());
  Fields shared(b, loads, std::make_shared<fem::LineMassSampler>(b, kPoints));
  Fields own(b, loads, nullptr);
  ASSERT_EQ(shared.axial.line_mass_sampler(), shared.lateral.line_mass_sampler());
  ASSERT_NE(own.axial.line_mass_sampler(), own.lateral.line_mass_sampler());
  const long n = static_cast<long>(kElements) * kPoints;
  // Up to t = 2.5 the burnout point x_b(t) = -50 + 100 (t - 2.5) / 0.5 lies aft of the grain
  // (no element cut); at t = 2.733, x_b = -3.4 cuts the element [-4, -3].
  for (double t : {0.5, 1.7, 2.4}) {
    grain->points = 0;
    shared.update(t);
    EXPECT_EQ(grain->points, n) << "t = " << t;
    shared.update(t);  // the same time again: nothing new to evaluate
    EXPECT_EQ(grain->points, n) << "t = " << t;
    grain->points = 0;
    own.update(t);
    EXPECT_EQ(grain->points, 2 * n) << "t = " << t;
  }
  grain->points = 0;
  shared.update(2.733);
  EXPECT_EQ(grain->points, n + 2 * 2 * kPoints);  // + two pieces of the cut element, per field
}

// The shared values give each field the very M(t) of its own sampler (the same doubles),
// and the highest-frequency bound reads the same values.
TEST(SharedLineMass, SameMatricesAsEachFieldAlone) {
  const fem::Body b = body(std::make_shared<fem::TaperedGrain>(-0.5 * kL, 0.5 * kL, 0.014, 0.006, 2.5, 3.0));
  const dyn::RocketLoads loads(b, test::paper_flow());
  Fields shared(b, loads, std::make_shared<fem::LineMassSampler>(b, kPoints));
  Fields own(b, loads, nullptr);
  for (double t : {0.0, 0.9, 2.6, 2.733, 2.99}) {
    shared.update(t);
    own.update(t);
    for (const auto& [s, o] : {std::pair<const dyn::FieldSystem*, const dyn::FieldSystem*>{&shared.axial, &own.axial},
                               {&shared.lateral, &own.lateral}}) {
      const auto& Ms = s->mass();
      const auto& Mo = o->mass();
      ASSERT_EQ(Ms.nonZeros(), Mo.nonZeros());
      for (Eigen::Index i = 0; i < Ms.nonZeros(); ++i) ASSERT_EQ(Ms.valuePtr()[i], Mo.valuePtr()[i]) << "t = " << t;
      EXPECT_EQ(s->highest_frequency(), o->highest_frequency());
    }
  }
}

// A sampler of another body or rule is refused when the system is built.
TEST(SharedLineMass, SamplerOfAnotherBodyOrRuleIsRefused) {
  const fem::Body b = body(std::make_shared<CountingGrain>());
  const fem::Body other = body(std::make_shared<CountingGrain>());
  const dyn::RocketLoads loads(b, test::paper_flow());
  EXPECT_THROW(dyn::AxialSystem(b, fem::MassScheme::consistent, kPoints, loads, false,
                                std::make_shared<fem::LineMassSampler>(b, 3)),
               std::invalid_argument);
  EXPECT_THROW(dyn::LateralSystem(b, fem::MassScheme::consistent, kPoints, loads, dyn::LateralForceModel{}, false,
                                  std::make_shared<fem::LineMassSampler>(other, kPoints)),
               std::invalid_argument);
}
