// The modal checks as the program sees them: the initial lateral shape's sign, and a mesh too
// fine for double precision refused with the key of its element count.
#include <gtest/gtest.h>

#include <cmath>
#include <toml++/toml.h>

#include "apps/deck.h"
#include "apps/input_error.h"
#include "apps/model_builder.h"
#include "apps/transient_setup.h"
#include "apps/verbs.h"
#include "dynamics/lateral_system.h"
#include "dynamics/rocket_loads.h"

using namespace vmbeam;
using namespace vmbeam::app;

// initial.lateral_mode = 1 with amplitude 0.1 on the paper deck: y(-L/2) = y(+L/2) = +0.1 at
// 100, 200, 400 and 1000 elements (it was +0.1 at 100 and -0.1 at 200 and 400).
TEST(InitialLateralShape, FirstModeIsPositiveAtTheEndsOnEveryMesh) {
  for (int n : {100, 200, 400, 1000}) {
    const Deck deck = load_deck("meshes/paper.toml", {"mesh.elements=" + std::to_string(n)});
    const fem::Body body = build_body(deck);
    const dyn::RocketLoads loads(body, flow_model(deck));
    const dyn::LateralSystem lateral(body, mass_scheme(deck), deck.mesh.quadrature_points, loads, {true, false}, false);
    for (int mode : {1, 2}) {
      const Eigen::VectorXd y = initial_lateral_shape(lateral, mode, 0.1);
      const Eigen::Index last = y.size() - 2;  // y dof of the forward end node
      EXPECT_NEAR(y[last], 0.1, 1e-12) << "mode " << mode << " at " << n;
      // Mode 1 is symmetric, mode 2 antisymmetric.
      EXPECT_NEAR(y[0], mode == 1 ? 0.1 : -0.1, 1e-9) << "mode " << mode << " at " << n;
    }
  }
}

namespace {

// The key an InputError from `vmbeam modes` names for a deck given as TOML text.
std::string refused_key(const std::string& text) {
  const Deck deck = parse_deck(toml::parse(text), {});
  VerbOptions opt;
  opt.json = true;
  opt.count = 3;
  try {
    verb_modes(deck, opt);
  } catch (const InputError& e) {
    return e.key();
  }
  return "";
}

const char* flow = R"(
[flow]
flow_area = 36.4
throat_area = 18.2
chamber_pressure = 2000
)";

}  // namespace

// A body graded 1000:1 with 60000 elements (end elements 1e-7 of the length) is refused with
// exit 2 naming mesh.elements; in the [[segment]] form, the segment of the short elements.
// (The frequencies used to be printed, wrong, with exit 0.)
TEST(ModesVerb, TooFineAMeshNamesItsElementCount) {
  const std::string body = R"(
[body]
length = 100.0
E = 30.0e6
area = 7.53
I = 92.79
[grain]
m0 = 0.011
burn_rate = 0.004
[mesh]
elements = 60000
grading = 1000.0
)";
  EXPECT_EQ(refused_key(body + flow), "mesh.elements");
  const std::string segments = R"(
[[segment]]
length = 50.0
E = 30.0e6
area = 7.53
I = 92.79
elements = 20
grain = { m0 = 0.011, burn_rate = 0.004 }
[[segment]]
length = 50.0
E = 30.0e6
area = 7.53
I = 92.79
elements = 60000
grading = 1000.0
grain = { m0 = 0.011, burn_rate = 0.004 }
)";
  EXPECT_EQ(refused_key(segments + flow), "segment.1.elements");
}
