// The job's processes: under mpirun or srun (a launcher's environment
// variables are set) and with MPI built in, main() initializes MPI and this
// names the ranks; a plain launch gets nullptr, one process, as before.
#pragma once

#include "engine/util/process_group.h"

namespace squama::app {

// Owns MPI for main(): Init_thread on construction when launched by mpirun
// or srun, Finalize on destruction.
class JobProcesses {
 public:
  JobProcesses(int& argc, char**& argv);
  ~JobProcesses();
  JobProcesses(const JobProcesses&) = delete;
  JobProcesses& operator=(const JobProcesses&) = delete;
};

const ProcessGroup* job_processes();  // nullptr: one process
// Ends every rank with `code` (a rank that fails must not leave the others
// waiting in a collective); returns only without MPI.
void abort_job(int code);

}  // namespace squama::app
