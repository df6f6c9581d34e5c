#include "app/job_processes.h"

#include <cstdlib>
#include <memory>
#include <vector>

#ifdef SQUAMA_HAVE_MPI
#include <mpi.h>
#endif

namespace squama::app {

namespace {

#ifdef SQUAMA_HAVE_MPI
class MpiProcessGroup : public ProcessGroup {
 public:
  MpiProcessGroup() {
    MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
    MPI_Comm_size(MPI_COMM_WORLD, &size_);
  }
  int rank() const override { return rank_; }
  int size() const override { return size_; }
  std::string allgather(const std::string& mine) const override {
    int n = static_cast<int>(mine.size());
    std::vector<int> counts(size_), offsets(size_);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    int total = 0;
    for (int r = 0; r < size_; ++r) {
      offsets[r] = total;
      total += counts[r];
    }
    std::string all(total, '\0');
    MPI_Allgatherv(mine.data(), n, MPI_BYTE, all.data(), counts.data(), offsets.data(), MPI_BYTE,
                   MPI_COMM_WORLD);
    return all;
  }

 private:
  int rank_ = 0, size_ = 1;
};
#endif

std::unique_ptr<ProcessGroup>& group() {
  static std::unique_ptr<ProcessGroup> g;
  return g;
}

#ifdef SQUAMA_HAVE_MPI
// Open MPI's mpirun, PMIx (Open MPI 4, Slurm's srun --mpi=pmix) or PMI
// (srun); SQUAMA_SINGLE_PROCESS (set for the child runs of `squama batch`)
// overrides them.
bool launched_by_mpi() {
  if (std::getenv("SQUAMA_SINGLE_PROCESS")) return false;
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMIX_RANK", "PMI_SIZE"})
    if (std::getenv(v)) return true;
  return false;
}
#endif

}  // namespace

JobProcesses::JobProcesses([[maybe_unused]] int& argc, [[maybe_unused]] char**& argv) {
#ifdef SQUAMA_HAVE_MPI
  if (!launched_by_mpi()) return;
  int provided = 0;
  MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
  group() = std::make_unique<MpiProcessGroup>();
#endif
}

JobProcesses::~JobProcesses() {
#ifdef SQUAMA_HAVE_MPI
  if (group()) {
    group().reset();
    MPI_Finalize();
  }
#endif
}

const ProcessGroup* job_processes() {
  const ProcessGroup* g = group().get();
  return g && g->size() > 1 ? g : nullptr;
}

void abort_job([[maybe_unused]] int code) {
#ifdef SQUAMA_HAVE_MPI
  if (job_processes()) MPI_Abort(MPI_COMM_WORLD, code);
#endif
}

}  // namespace squama::app
