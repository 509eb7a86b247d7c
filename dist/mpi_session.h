// MPI for the program: started only when a launcher (mpirun, Slurm's srun) started this
// process, so that a plain `quicksand …` never touches MPI. Threads: the engine's OpenMP loops
// run inside each rank, and only the main thread calls MPI (MPI_THREAD_FUNNELED).
#pragma once

namespace qs::dist {

// Whether an MPI launcher started this process (Open MPI's or PMI's rank in the environment).
bool launchedByMpirun();

class MpiSession {
 public:
  // MPI_Init_thread when launchedByMpirun(), else nothing (one rank of one).
  MpiSession(int& argc, char**& argv);
  ~MpiSession();
  MpiSession(const MpiSession&) = delete;
  MpiSession& operator=(const MpiSession&) = delete;

  bool active() const { return active_; }

 private:
  bool active_ = false;
};

// MPI_COMM_WORLD's rank and size (0 and 1 without a session).
int worldRank();
int worldSize();

}  // namespace qs::dist
