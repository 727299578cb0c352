// The processes that share a sweep: the ranks of an MPI job, or this process alone.
#pragma once

#include <string>
#include <vector>

namespace vmbeam::app {

/// Under an MPI launcher (mpirun sets OMPI_COMM_WORLD_SIZE, PMI_SIZE or PMIX_RANK) and with
/// VMBEAM_MPI, the ranks of MPI_COMM_WORLD; otherwise one rank, and MPI is never
/// initialized (a serial sweep needs no MPI runtime). Every call below is collective: all
/// ranks make it, in the same order.
class SweepRanks {
 public:
  /// Initializes MPI when launched by an MPI launcher. A vmbeam built without MPI but started
  /// as several ranks throws InputError naming mpirun (each would run the whole study).
  SweepRanks(int& argc, char**& argv);
  /// Finalizes MPI if this object initialized it.
  ~SweepRanks();
  SweepRanks(const SweepRanks&) = delete;
  SweepRanks& operator=(const SweepRanks&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// Ranks on this machine (sharing its cores), this one included.
  int local_size() const { return local_size_; }
  /// Rank 0's value, on every rank.
  int broadcast(int value) const;
  std::string broadcast(const std::string& text) const;
  /// The largest value over the ranks, on every rank.
  int max(int value) const;
  /// On rank 0, every rank's text in rank order; elsewhere empty.
  std::vector<std::string> gather(const std::string& text) const;

 private:
  [[maybe_unused]] bool initialized_ = false;
  int rank_ = 0, size_ = 1, local_size_ = 1;
};

/// Whether this vmbeam was built with MPI (VMBEAM_MPI).
bool built_with_mpi();

}  // namespace vmbeam::app
