#include "apps/sweep_ranks.h"

#include <cstdlib>

#include "apps/input_error.h"

#ifdef VMBEAM_HAVE_MPI
#define OMPI_SKIP_MPICXX 1   // the C API only: the C++ bindings are deprecated and not linked
#define MPICH_SKIP_MPICXX 1
#include <mpi.h>
#endif

namespace vmbeam::app {

namespace {

// The world size an MPI launcher announces in the environment (0 when there is none):
// Open MPI's mpirun, and the PMI / PMIx process managers of MPICH, Slurm and others.
int launcher_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE"}) {
    if (const char* v = std::getenv(name)) return std::atoi(v);
  }
  return std::getenv("PMIX_RANK") ? 1 : 0;
}

}  // namespace

bool built_with_mpi() {
#ifdef VMBEAM_HAVE_MPI
  return true;
#else
  return false;
#endif
}

#ifdef VMBEAM_HAVE_MPI

SweepRanks::SweepRanks(int& argc, char**& argv) {
  if (launcher_size() == 0) return;
  MPI_Init(&argc, &argv);
  initialized_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm local;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &local);
  MPI_Comm_size(local, &local_size_);
  MPI_Comm_free(&local);
}

SweepRanks::~SweepRanks() {
  if (initialized_) MPI_Finalize();
}

int SweepRanks::broadcast(int value) const {
  if (size_ > 1) MPI_Bcast(&value, 1, MPI_INT, 0, MPI_COMM_WORLD);
  return value;
}

std::string SweepRanks::broadcast(const std::string& text) const {
  if (size_ == 1) return text;
  int n = broadcast(static_cast<int>(text.size()));
  std::string out = rank_ == 0 ? text : std::string(static_cast<std::size_t>(n), '\0');
  MPI_Bcast(out.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD);
  return out;
}

int SweepRanks::max(int value) const {
  int out = value;
  if (size_ > 1) MPI_Allreduce(&value, &out, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return out;
}

std::vector<std::string> SweepRanks::gather(const std::string& text) const {
  if (size_ == 1) return {text};
  const int n = static_cast<int>(text.size());
  std::vector<int> sizes(rank_ == 0 ? static_cast<std::size_t>(size_) : 0);
  MPI_Gather(&n, 1, MPI_INT, sizes.data(), 1, MPI_INT, 0, MPI_COMM_WORLD);
  std::vector<int> offsets(sizes.size());
  std::string all;
  if (rank_ == 0) {
    int total = 0;
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      offsets[i] = total;
      total += sizes[i];
    }
    all.resize(static_cast<std::size_t>(total));
  }
  MPI_Gatherv(text.data(), n, MPI_CHAR, all.data(), sizes.data(), offsets.data(), MPI_CHAR, 0, MPI_COMM_WORLD);
  std::vector<std::string> out;
  for (std::size_t i = 0; i < sizes.size(); ++i) {
    out.push_back(all.substr(static_cast<std::size_t>(offsets[i]), static_cast<std::size_t>(sizes[i])));
  }
  return out;
}

#else

SweepRanks::SweepRanks(int&, char**&) {
  if (const int n = launcher_size(); n > 1) {
    throw InputError("mpirun", "-n " + std::to_string(n),
                     "this vmbeam was built without MPI (VMBEAM_MPI=OFF): every process would run "
                     "the whole study; run the sweep without mpirun, or rebuild with MPI");
  }
}

SweepRanks::~SweepRanks() = default;
int SweepRanks::broadcast(int value) const { return value; }
std::string SweepRanks::broadcast(const std::string& text) const { return text; }
int SweepRanks::max(int value) const { return value; }
std::vector<std::string> SweepRanks::gather(const std::string& text) const { return {text}; }

#endif

}  // namespace vmbeam::app
