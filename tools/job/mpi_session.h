#pragma once
// The program's MPI world, when it has one. MPI starts only when the
// process was launched by an MPI launcher (mpirun, srun, a batch system's
// mpiexec) and the build found MPI; otherwise the session is a world of one
// and commands run locally. Only the thread that made the session calls MPI
// (MPI_THREAD_FUNNELED): worker threads compute, the main thread talks.

#include <string>

namespace brownout::tools {

class MpiSession {
 public:
  MpiSession();
  ~MpiSession();  // MPI_Finalize, when it was started
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  // True when the build has MPI (find_package(MPI) found it).
  static bool built_with_mpi();
  // The launcher's rank and size from its environment (Open MPI, PMIx,
  // PMI: MPICH and Slurm), whether or not the build has MPI: {0, 1} when
  // not launched.
  static int launcher_rank();
  static int launcher_size();

  bool active() const { return active_; }  // MPI was started
  int rank() const { return rank_; }
  int size() const { return size_; }

  // The largest of every rank's `status`, on every rank: after each rank's
  // own checks, all go on (0) or all stop, with no rank left waiting.
  int agree_status(int status) const;
  // The sum of every rank's `value`, on every rank.
  long sum(long value) const;
  // Waits for every rank.
  void barrier() const;

 private:
  bool active_ = false;
  int rank_ = 0, size_ = 1;
};

}  // namespace brownout::tools
