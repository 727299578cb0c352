// The study file: grid and zip expansion, ranges, the order of the overrides, the refusals that
// name the study key, and study.csv's quoting.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "apps/input_error.h"
#include "apps/study.h"
#include "apps/study_table.h"
#include "sweep_support.h"

namespace {

using namespace vmbeam::app;
namespace fs = std::filesystem;

fs::path folder() {
  static const fs::path f = [] {
    const fs::path p = vmbeam::test::fresh_folder("study_unit");
    vmbeam::test::write_file(p / "base.toml", vmbeam::test::sweep_base_deck());
    return p;
  }();
  return f;
}

Study study(const std::string& text, const std::vector<std::string>& extra = {}) {
  return parse_study(toml::parse(text), folder().string(), "study.toml", extra);
}

std::string key_of(const std::string& text) {
  try {
    study(text);
  } catch (const InputError& e) {
    return e.key();
  }
  return "<accepted>";
}

TEST(Study, GridIsEveryCombinationWithTheFirstParameterSlowest) {
  const Study s = study(R"(
deck = "base.toml"
[[parameter]]
key = "body.I"
values = [10.0, 20.0, 30.0]
[[parameter]]
key = "solver.method"
values = ["newmark", "hht"]
)");
  ASSERT_EQ(s.case_count(), 6u);
  EXPECT_EQ(s.deck, (folder() / "base.toml").lexically_normal().string());
  const std::vector<std::vector<std::string>> want = {
      {"body.I=10.0", "solver.method=\"newmark\""}, {"body.I=10.0", "solver.method=\"hht\""},
      {"body.I=20.0", "solver.method=\"newmark\""}, {"body.I=20.0", "solver.method=\"hht\""},
      {"body.I=30.0", "solver.method=\"newmark\""}, {"body.I=30.0", "solver.method=\"hht\""}};
  for (std::size_t i = 0; i < 6; ++i) EXPECT_EQ(s.make_case(i).sets, want[i]) << "case " << i;
  EXPECT_EQ(s.parameters[1].labels[1], "hht");  // study.csv shows strings unquoted
}

TEST(Study, ZipPairsTheIthValuesAndFixedSetsComeFirst) {
  const Study s = study(R"(
deck = "base.toml"
combine = "zip"
set = ["solver.t_end=0.001"]
[[parameter]]
key = "body.I"
values = [1, 2, 3]
[[parameter]]
key = "mesh.elements"
values = [10, 20, 30]
)", {"mesh.quadrature_points=3"});
  ASSERT_EQ(s.case_count(), 3u);
  EXPECT_EQ(s.make_case(2).sets,
            (std::vector<std::string>{"solver.t_end=0.001", "mesh.quadrature_points=3", "body.I=3", "mesh.elements=30"}));
  EXPECT_EQ(s.make_case(0).value_index, (std::vector<std::size_t>{0, 0}));
}

TEST(Study, RangesByCountStepAndLogSpacing) {
  const Study s = study(R"(
deck = "base.toml"
[[parameter]]
key = "a"
from = 0.0
to = 1.0
count = 5
[[parameter]]
key = "b"
from = 10
to = 40
step = 15
[[parameter]]
key = "c"
from = 1.0
to = 1000.0
count = 4
spacing = "log"
[[parameter]]
key = "d"
from = 0.1
to = 0.3
step = 0.1
)");
  const auto& a = s.parameters[0].values;
  ASSERT_EQ(a.size(), 5u);
  for (std::size_t i = 0; i < 5; ++i) EXPECT_EQ(std::stod(a[i]), 0.25 * static_cast<double>(i));  // exact in binary
  EXPECT_EQ(a[0], "0.0");  // stays a float
  EXPECT_EQ(s.parameters[1].values, (std::vector<std::string>{"10", "25", "40"}));  // integers stay integers
  const auto& c = s.parameters[2].values;
  ASSERT_EQ(c.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_NEAR(std::stod(c[i]), std::pow(10.0, static_cast<double>(i)), 1e-12 * std::pow(10.0, static_cast<double>(i)));
  // 0.1 + 2 * 0.1 is 0.30000000000000004: the end is reached despite the round-off.
  ASSERT_EQ(s.parameters[3].values.size(), 3u);
  EXPECT_NEAR(std::stod(s.parameters[3].values[2]), 0.3, 1e-15);
  EXPECT_EQ(s.case_count(), 5u * 3u * 4u * 3u);
}

TEST(Study, RefusalsNameTheStudyKey) {
  const std::string head = "deck = \"base.toml\"\n";
  EXPECT_EQ(key_of(head + "[[parameter]]\nkey = \"body.I\"\nvals = [1.0]\n"), "parameter.0.vals");
  EXPECT_EQ(key_of(head + "[[parameter]]\nkey = \"body.I\"\nvalues = []\n"), "parameter.0.values");
  EXPECT_EQ(key_of(head + "[[parameter]]\nvalues = [1.0]\n"), "parameter.0.key");
  EXPECT_EQ(key_of(head + "[[parameter]]\nkey = \"body.I=3\"\nvalues = [1.0]\n"), "parameter.0.key");
  EXPECT_EQ(key_of(head + "[[parameter]]\nkey = \"a\"\nvalues = [1]\n[[parameter]]\nkey = \"a\"\nvalues = [2]\n"), "parameter.1.key");
  EXPECT_EQ(key_of(head + "combine = \"zip\"\n[[parameter]]\nkey = \"a\"\nvalues = [1, 2]\n[[parameter]]\nkey = \"b\"\nvalues = [1]\n"), "parameter.1.values");
  EXPECT_EQ(key_of(head + "combine = \"cross\"\n[[parameter]]\nkey = \"a\"\nvalues = [1]\n"), "combine");
  EXPECT_EQ(key_of(head + "[[parameter]]\nkey = \"a\"\nfrom = 10\nto = 41\ncount = 4\n"), "parameter.0.count");
  EXPECT_EQ(key_of(head + "[[parameter]]\nkey = \"a\"\nfrom = 1.0\nto = 2.0\n"), "parameter.0.count");
  EXPECT_EQ(key_of(head + "[[parameter]]\nkey = \"a\"\nfrom = 1.0\nto = 2.0\nstep = -0.5\n"), "parameter.0.step");
  EXPECT_EQ(key_of(head + "[[parameter]]\nkey = \"a\"\nfrom = 0.0\nto = 2.0\ncount = 3\nspacing = \"log\"\n"), "parameter.0.from");
  EXPECT_EQ(key_of(head + "[[parameter]]\nkey = \"a\"\nvalues = [1]\nfrom = 1\n"), "parameter.0.from");
  EXPECT_EQ(key_of(head + "set = \"body.I=3\"\n[[parameter]]\nkey = \"a\"\nvalues = [1]\n"), "set");
  EXPECT_EQ(key_of(head + "colour = 1\n[[parameter]]\nkey = \"a\"\nvalues = [1]\n"), "colour");
  EXPECT_EQ(key_of(head), "parameter");
  EXPECT_EQ(key_of("deck = \"missing.toml\"\n[[parameter]]\nkey = \"a\"\nvalues = [1]\n"), "deck");
  EXPECT_EQ(key_of(head + "[[parameter]]\nkey = \"a\"\nfrom = 1\nto = 100000\ncount = 100000\n[[parameter]]\nkey = \"b\"\nvalues = [1, 2]\n"), "parameter");
}

TEST(Study, ArrayAndTableValuesBecomeInlineToml) {
  const Study s = study(R"(
deck = "base.toml"
[[parameter]]
key = "output.shape_times"
values = [[0.0, 0.001], [2]]
[[parameter]]
key = "flow.chamber_pressure"
values = [{ p0 = 2000.0, amplitude = 0.1, frequency = 4502.06 }]
)");
  EXPECT_EQ(s.make_case(0).sets[0], "output.shape_times=[0.0, 0.001]");
  EXPECT_EQ(s.make_case(1).sets[0], "output.shape_times=[2]");
  EXPECT_EQ(s.make_case(0).sets[1], "flow.chamber_pressure={ \"amplitude\" = 0.1, \"frequency\" = 4502.06, \"p0\" = 2000.0 }");
}

TEST(Study, CaseNamesArePaddedToTheLargestIndex) {
  const Study s = study("deck = \"base.toml\"\n[[parameter]]\nkey = \"a\"\nfrom = 1\nto = 12345\nstep = 1\n");
  EXPECT_EQ(s.case_name(7), "case_00007");
  const Study t = study("deck = \"base.toml\"\n[[parameter]]\nkey = \"a\"\nvalues = [1, 2]\n");
  EXPECT_EQ(t.case_name(1), "case_0001");
}

TEST(StudyTable, FieldsWithCommasOrQuotesAreQuoted) {
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a, b"), "\"a, b\"");
  EXPECT_EQ(csv_field("say \"x\""), "\"say \"\"x\"\"\"");
  const auto rows = vmbeam::test::parse_csv(csv_field("a,\"b\"\nc") + ",d\n");
  ASSERT_EQ(rows.size(), 1u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"a,\"b\"\nc", "d"}));
}

}  // namespace
