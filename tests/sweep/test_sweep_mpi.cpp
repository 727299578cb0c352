// The same study under `mpirun -n 2` and serially: the ranks share the cases and rank 0's
// study.csv equals the serial one.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <set>

#include "../cli/cli_runner.h"
#include "sweep_support.h"

namespace {

namespace fs = std::filesystem;
using vmbeam::test::read_file;

TEST(SweepMpi, TwoRanksShareTheCasesAndWriteTheSerialStudyCsv) {
  const fs::path dir = vmbeam::test::fresh_folder("mpi");
  vmbeam::test::write_file(dir / "base.toml", vmbeam::test::sweep_base_deck());
  // Five cases, one of them refused (body.I = -1), so that the failures travel to rank 0 too.
  vmbeam::test::write_file(dir / "study.toml", R"(deck = "base.toml"
[[parameter]]
key = "body.I"
values = [92.79, -1.0, 164.96, 371.16, 1484.64]
[[parameter]]
key = "mesh.elements"
values = [10, 12]
)");
  const std::string study = (dir / "study.toml").string();
  const auto serial = vmbeam::test::run_vmbeam("sweep " + study + " -o " + (dir / "serial").string());
  ASSERT_EQ(serial.status, 1) << serial.err;  // the refused cases

  // CI runs as root, which Open MPI refuses unless told; two ranks on a 2-core machine that
  // other tests share need --oversubscribe. LeakSanitizer (scripts/sanitize.sh) would report
  // the MPI runtime's own allocations at exit.
  const char* asan = std::getenv("ASAN_OPTIONS");
  const std::string env = "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 ASAN_OPTIONS=" +
                          std::string(asan ? asan : "") + ":detect_leaks=0 ";
  const auto mpi = vmbeam::test::run_shell(env + VMBEAM_MPIEXEC + " -n 2 --oversubscribe " + VMBEAM_EXE + " sweep " +
                                           study + " -o " + (dir / "mpi").string());
  ASSERT_EQ(mpi.status, 1) << mpi.out << mpi.err;
  EXPECT_NE(mpi.out.find("[rank 1] case_"), std::string::npos) << mpi.out;

  const auto a = vmbeam::test::read_study(dir / "serial" / "study.csv");
  const auto b = vmbeam::test::read_study(dir / "mpi" / "study.csv");
  ASSERT_EQ(a.size(), 10u);
  ASSERT_EQ(b.size(), a.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    ASSERT_EQ(a[i].size(), b[i].size()) << "row " << i;
    for (const auto& [column, cell] : a[i]) {
      if (column == "wall_time_s") continue;  // the one figure that is not a result of the inputs
      EXPECT_EQ(b[i].at(column), cell) << "row " << i << ", " << column;  // exact: the same text
    }
  }
  // Both ranks ran cases (case.json records the rank).
  std::set<int> ranks;
  for (const auto& e : fs::directory_iterator(dir / "mpi")) {
    if (e.path().filename().string().rfind("case_", 0) != 0) continue;
    ranks.insert(nlohmann::json::parse(read_file(e.path() / "case.json"))["rank"].get<int>());
  }
  EXPECT_EQ(ranks, (std::set<int>{0, 1}));
}

}  // namespace
