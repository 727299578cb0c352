// `vmbeam modes` and `check` under model.end_loads and model.gas_coriolis: the rigid-rotation
// pseudo-mode of each end-load model against its closed form (docs/flow_terms.md Sec. 6).
#include <gtest/gtest.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "apps/deck.h"
#include "apps/deck_modes.h"
#include "apps/input_error.h"
#include "apps/model_builder.h"
#include "apps/verbs.h"

using namespace vmbeam;
using namespace vmbeam::app;

namespace {

// meshes/paper.toml: L = 100, m = 0.011, p = 2000, A_F = 36.4, A_T = 18.2, k_N = 0.236.
constexpr double L = 100.0, m = 0.011, F_f = 2000.0 * 36.4, F_a = 0.236 * 2000.0 * 36.4 * 0.5;
// The rotation about the centre of mass under the axis-fixed quasi-static P = F_a + T (x + L/2) / L:
// w^2 = int P dx / I_cm = L (F_a + F_f) / 2 / (m L^3 / 12) = 4439.47 (66.63 rad/s).
constexpr double omega2_axis_fixed = L * (F_a + F_f) / 2.0 / (m * L * L * L / 12.0);

// The rigid lateral mode of largest |w| (the rotation; the translation is an exact zero).
double rotation_omega(const fem::ModalResult& r) {
  double w = 0.0;
  for (const auto& mode : r.rigid)
    if (std::abs(mode.omega) > std::abs(w)) w = mode.omega;
  return w;
}

}  // namespace

TEST(FollowerModes, RigidRotationQuotientIsIntPOverInertiaAxisFixedAndZeroFollower) {
  for (const char* loads : {"\"axis-fixed\"", "\"follower\""}) {
    const Deck deck = load_deck("meshes/paper.toml", {std::string("model.end_loads=") + loads});
    const RigidRotation r = rigid_rotation(deck, build_body(deck), 0.0);
    EXPECT_NEAR(r.inertia, m * L * L * L / 12.0, 1e-12 * m * L * L * L);
    EXPECT_NEAR(r.axis_fixed_omega2, omega2_axis_fixed, 1e-10 * omega2_axis_fixed);
    EXPECT_NEAR(r.follower_omega2, 0.0, 1e-10 * omega2_axis_fixed);
  }
}

// The full eigen-solve: axis-fixed, the rotation is a pseudo-mode near sqrt(int P / I) (it
// couples with the symmetric bending modes through K_G, which moves it by less than 0.5 %);
// follower, both rigid eigenvalues are zero (a defective pair: round-off of order
// sqrt(eps) in w^2, so |w| < 0.05 rad/s against 66.6).
TEST(FollowerModes, PseudoModeIsZeroWithFollowerLoadsAndIntPWithAxisFixed) {
  const Deck fixed = load_deck("meshes/paper.toml", {});
  const Deck follower = load_deck("meshes/paper.toml", {"model.end_loads=\"follower\""});
  const auto mf = deck_frozen_modes(fixed, build_body(fixed), 0.0, 3);
  const auto mo = deck_frozen_modes(follower, build_body(follower), 0.0, 3);
  EXPECT_NEAR(rotation_omega(mf.lateral), std::sqrt(omega2_axis_fixed), 5e-3 * std::sqrt(omega2_axis_fixed));
  ASSERT_EQ(mo.lateral.rigid.size(), 2u);
  for (const auto& mode : mo.lateral.rigid) EXPECT_LT(std::abs(mode.omega), 0.05);
  // The flexible spectrum stays close to the axis-fixed one (K_F is a rank-two end term).
  EXPECT_NEAR(mo.lateral.flexible[0].omega, mf.lateral.flexible[0].omega, 0.05 * mf.lateral.flexible[0].omega);
}

TEST(FlowTermKeys, CheckReportsTheCoriolisTermAndTheEndLoads) {
  const Deck deck = load_deck("meshes/paper.toml", {"model.gas_coriolis=true", "model.end_loads=\"follower\""});
  const nlohmann::json j = check_report(deck);
  EXPECT_TRUE(j["flow"]["options"]["gas_coriolis"].get<bool>());
  EXPECT_TRUE(j["flow"]["options"]["coriolis"].get<bool>());
  EXPECT_FALSE(j["flow"]["options"]["pipe_flow"].get<bool>());
  EXPECT_EQ(j["flow"]["options"]["end_loads"].get<std::string>(), "follower");
  const Deck plain = load_deck("meshes/paper.toml", {"model.pipe_flow=true"});
  const nlohmann::json k = check_report(plain);
  EXPECT_FALSE(k["flow"]["options"]["gas_coriolis"].get<bool>());
  EXPECT_TRUE(k["flow"]["options"]["coriolis"].get<bool>());  // pipe_flow applies it too
  EXPECT_EQ(k["flow"]["options"]["end_loads"].get<std::string>(), "axis-fixed");
  try {
    load_deck("meshes/paper.toml", {"model.end_loads=\"turning\""});
    ADD_FAILURE() << "an unknown end-load model was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "model.end_loads");
  }
}
