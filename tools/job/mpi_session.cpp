#include "tools/job/mpi_session.h"

#include <cstdlib>

#include "common/error.h"

#ifdef BROWNOUT_HAVE_MPI
#include <mpi.h>
#endif

namespace brownout::tools {
namespace {

// The first of these variables that is set, as a whole number; -1 if none.
int env_number(std::initializer_list<const char*> names) {
  for (const char* name : names)
    if (const char* v = std::getenv(name); v && *v) {
      char* end = nullptr;
      const long n = std::strtol(v, &end, 10);
      if (*end == '\0' && n >= 0 && n < (1 << 24)) return int(n);
    }
  return -1;
}

}  // namespace

bool MpiSession::built_with_mpi() {
#ifdef BROWNOUT_HAVE_MPI
  return true;
#else
  return false;
#endif
}

int MpiSession::launcher_rank() {
  const int r = env_number({"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"});
  return r < 0 ? 0 : r;
}

int MpiSession::launcher_size() {
  const int s = env_number({"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"});
  return s < 1 ? 1 : s;
}

MpiSession::MpiSession() {
#ifdef BROWNOUT_HAVE_MPI
  // A singleton MPI start (no launcher) costs seconds and may warn about
  // the network: a run without a launcher is a local run.
  if (launcher_size() <= 1 && env_number({"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_RANK"}) < 0) return;
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided) != MPI_SUCCESS)
    throw SystemError("MPI: MPI_Init_thread failed");
  active_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
#endif
}

MpiSession::~MpiSession() {
#ifdef BROWNOUT_HAVE_MPI
  if (active_) MPI_Finalize();
#endif
}

int MpiSession::agree_status(int status) const {
#ifdef BROWNOUT_HAVE_MPI
  int largest = status;
  if (active_) MPI_Allreduce(&status, &largest, 1, MPI_INT, MPI_MAX, MPI_COMM_WORLD);
  return largest;
#else
  return status;
#endif
}

long MpiSession::sum(long value) const {
#ifdef BROWNOUT_HAVE_MPI
  long total = value;
  if (active_) MPI_Allreduce(&value, &total, 1, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  return total;
#else
  return value;
#endif
}

void MpiSession::barrier() const {
#ifdef BROWNOUT_HAVE_MPI
  if (active_) MPI_Barrier(MPI_COMM_WORLD);
#endif
}

}  // namespace brownout::tools
