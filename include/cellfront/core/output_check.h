#pragma once

#include <fstream>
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

  /**
   * Resuming a run from a checkpoint: on the root rank, cut `file` back to
   * the `bytes` it had when the checkpoint was written (the rows after it
   * are written again) and open it in `stream` for appending. Collective:
   * every rank of `comm` throws if the file is missing, shorter than that,
   * or cannot be opened.
   */
  void
  reopen_for_append(const MPI_Comm           comm,
                    const bool               root,
                    const std::string       &file,
                    const unsigned long long bytes,
                    std::ofstream           &stream);

  /// The cause of the last failed system call (strerror(errno)), or
  /// "unknown cause".
  std::string
  last_system_error();
} // namespace cellfront
