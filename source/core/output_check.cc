#include <cellfront/core/output_check.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <cerrno>
#include <cstring>

namespace cellfront
{
  using namespace dealii;

  void
  check_written(const MPI_Comm     comm,
                const bool         failed,
                const std::string &file,
                const std::string &cause)
  {
    const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(comm);
    const unsigned int rank    = Utilities::MPI::this_mpi_process(comm);
    const unsigned int first
      = Utilities::MPI::min(failed ? rank : n_ranks, comm);
    if (first == n_ranks)
      return;
    std::string problem
      = failed ? "cannot write '" + file + "' (" + cause + ")" : "";
    problem = Utilities::MPI::broadcast(comm, problem, first);
    AssertThrow(false,
                ExcMessage(problem
                           + "; the run stops (the files written before are "
                             "complete)."));
  }



  std::string
  last_system_error()
  {
    return errno != 0 ? std::strerror(errno) : "unknown cause";
  }
} // namespace cellfront
