#pragma once

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_acceptor.h>

#include <string>

namespace cellfront
{
  /**
   * When and where a run writes checkpoints, from which `cellfront --resume
   * DIR` continues it (README, "Restarting a run"). A checkpoint is a
   * folder: the distributed mesh with the flow's solution history
   * (`mesh*`, p4est's format, written by all ranks), the serial state of
   * the rest (`state.bin`: times, clock, fronts, bonds, diagnostics) and the
   * parameters the run read (`parameters.prm`). It is written into
   * `DIR.tmp` and then renamed to `DIR`, the one before it to
   * `DIR.previous`, so a run killed while writing leaves a complete one.
   */
  class CheckpointParameters : public dealii::ParameterAcceptor
  {
  public:
    CheckpointParameters();

    unsigned int step_interval      = 0;
    double       wall_time_interval = 0.;
    std::string  directory          = "";
    bool         print_final_state  = false;

    bool
    enabled() const
    {
      return step_interval > 0 || wall_time_interval > 0;
    }

    /// The checkpoint folder: `directory`, or `checkpoint` in the output
    /// directory.
    std::string
    folder(const std::string &output_directory) const;
  };



  namespace checkpoint
  {
    /// The folder a checkpoint is written into before it is renamed.
    inline std::string
    temporary(const std::string &folder)
    {
      return folder + ".tmp";
    }

    /// Start a checkpoint: an empty temporary folder (collective).
    void
    begin(const std::string &folder, const MPI_Comm comm);

    /// Finish one (collective): the temporary folder becomes `folder`, the
    /// checkpoint before it `folder.previous`.
    void
    commit(const std::string &folder, const MPI_Comm comm);

    /// The checkpoint to resume from: `folder` if it is complete, else
    /// `folder.previous` (a run killed between the two renames of
    /// commit()); throws if neither is.
    std::string
    find(const std::string &folder);
  } // namespace checkpoint
} // namespace cellfront
