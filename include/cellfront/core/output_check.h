#pragma once

#include <string>

#include <mpi.h>

namespace cellfront
{
  /**
   * After a rank wrote (or failed to write) `file`: on every rank of `comm`,
   * throw "cannot write 'FILE' (CAUSE)" when the write failed on any rank,
   * so that all ranks stop together, cleanly. Collective: every rank calls
   * it, with `failed = false` where it wrote nothing.
   */
  void
  check_written(const MPI_Comm     comm,
                const bool         failed,
                const std::string &file,
                const std::string &cause);

  /// The cause of the last failed system call (strerror(errno)), or
  /// "unknown cause".
  std::string
  last_system_error();
} // namespace cellfront
