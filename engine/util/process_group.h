// The processes of one job (Open MPI ranks launched by mpirun or srun): this
// process's rank, their count, and the one collective the learners need.
// engine/ sees only this interface; app/ provides the MPI implementation, and
// a plain launch has none (nullptr: one process).
#pragma once

#include <string>

namespace squama {

class ProcessGroup {
 public:
  virtual ~ProcessGroup() = default;
  virtual int rank() const = 0;
  virtual int size() const = 0;
  // Every rank's bytes, concatenated in rank order, on every rank.
  virtual std::string allgather(const std::string& mine) const = 0;
};

inline int rank_of(const ProcessGroup* g) {
  return g ? g->rank() : 0;
}
inline int ranks_of(const ProcessGroup* g) {
  return g ? g->size() : 1;
}

}  // namespace squama
