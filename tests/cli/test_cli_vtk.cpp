// The ParaView and mode-shape outputs' bad input and failed writes through the program (their
// contents are checked against closed forms by tests/output/check_vtk_output.py).
#include <gtest/gtest.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "cli_runner.h"

namespace fs = std::filesystem;
using vmbeam::test::run_shell;
using vmbeam::test::run_vmbeam;

namespace {

fs::path fresh(const std::string& name) {
  const auto p = fs::temp_directory_path() / ("vmbeam_vtk_" + name);
  fs::remove_all(p);
  return p;
}

const std::string kShort = " --set mesh.elements=10 --set solver.t_end=0.0005";

}  // namespace

TEST(CliVtk, BadOutputOptionsNameTheirKey) {
  const std::vector<std::pair<std::string, std::string>> cases{
      {"output.frame='\"body\"'", "output.frame"},
      {"output.vtk_every=-1", "output.vtk_every"},
      {"output.vtk_every=5", "output.vtk_every"},  // without output.vtk = true
      {"output.vtk=3", "output.vtk"},
  };
  for (const auto& [set, key] : cases) {
    const fs::path dir = fresh("bad");
    const auto r = run_vmbeam("run meshes/paper.toml -o " + dir.string() + kShort + " --set " + set);
    EXPECT_EQ(r.status, 2) << set << ": " << r.err;
    EXPECT_NE(r.err.find(key), std::string::npos) << set << ": " << r.err;
    EXPECT_FALSE(fs::exists(dir)) << set;
  }
}

TEST(CliVtk, ModesOutputThatIsAFileIsRefused) {
  const fs::path file = fresh("file");
  { std::ofstream(file) << "x"; }
  const auto r = run_vmbeam("modes meshes/paper.toml -o " + file.string());
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_NE(r.err.find("-o"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  fs::remove(file);
}

// Under a file-size limit (32 KiB, SIGXFSZ ignored so write(2) fails with EFBIG) the first .vtu
// series and the mode shapes overflow: exit 1 with the reason, and no folder at all.
TEST(CliVtk, FailedWriteLeavesNothing) {
  const std::vector<std::string> commands{
      "run meshes/paper.toml --set output.vtk=true --set mesh.elements=1000 --set solver.t_end=0.0001 --set output.shape_times=[0.0]",
      "modes meshes/paper.toml --set mesh.elements=2000 --count 5",
  };
  for (const auto& c : commands) {
    const fs::path dir = fresh("fsize");
    const auto r = run_shell("sh -c 'trap \"\" XFSZ; ulimit -f 64; exec " + std::string(VMBEAM_EXE) + " " + c +
                             " -o " + dir.string() + "'");
    EXPECT_EQ(r.status, 1) << c << ": " << r.err;
    EXPECT_NE(r.err.find(std::strerror(EFBIG)), std::string::npos) << r.err;
    EXPECT_FALSE(fs::exists(dir)) << c;
  }
}
