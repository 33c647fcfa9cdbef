#include <cellfront/core/checkpoint.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/utilities.h>

#include <filesystem>
#include <fstream>

namespace cellfront
{
  using namespace dealii;

  CheckpointParameters::CheckpointParameters()
    : ParameterAcceptor("/checkpoint")
  {
    add_parameter("step interval",
                  step_interval,
                  "Write a checkpoint every this many steps (0: not by "
                  "steps). `cellfront --resume FOLDER` continues the run from "
                  "the last one (README, 'Restarting a run'). The step after "
                  "a checkpoint builds the momentum matrix and its AMG "
                  "afresh, in a resumed run as in an uninterrupted one, so "
                  "that both give the same result; the cadence thus changes "
                  "a run at the level of the solver tolerance.",
                  this->prm,
                  Patterns::Integer(0));
    add_parameter("wall time interval",
                  wall_time_interval,
                  "Write a checkpoint when this many minutes of wall time "
                  "have passed since the start or the last checkpoint (0: "
                  "not by wall time). Either interval, or both, may be set.",
                  this->prm,
                  Patterns::Double(0));
    add_parameter("directory",
                  directory,
                  "The checkpoint folder (empty: 'checkpoint' in the output "
                  "directory). Each checkpoint is written into FOLDER.tmp and "
                  "renamed to FOLDER; the one before it is kept as "
                  "FOLDER.previous.",
                  this->prm,
                  Patterns::Anything());
    add_parameter("print final state",
                  print_final_state,
                  "At the end, print the l2 norms of velocity and pressure "
                  "and the sums of the marker coordinates with 17 digits (to "
                  "compare a resumed run with an uninterrupted one).");
  }



  std::string
  CheckpointParameters::folder(const std::string &output_directory) const
  {
    return directory.empty() ? output_directory + "/checkpoint" : directory;
  }



  namespace checkpoint
  {
    void
    begin(const std::string &folder, const MPI_Comm comm)
    {
      namespace fs = std::filesystem;
      std::string failure;
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        try
          {
            fs::remove_all(temporary(folder));
            fs::create_directories(temporary(folder));
          }
        catch (const std::exception &e)
          {
            failure = e.what();
          }
      failure = Utilities::MPI::broadcast(comm, failure, 0);
      AssertThrow(failure.empty(),
                  ExcMessage("cannot write the checkpoint folder "
                             + temporary(folder) + ": " + failure));
    }



    void
    commit(const std::string &folder, const MPI_Comm comm)
    {
      namespace fs = std::filesystem;
      MPI_Barrier(comm);
      std::string failure;
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        try
          {
            // At every moment one complete checkpoint exists: folder (or,
            // between the renames, folder.previous) and folder.tmp.
            const std::string previous = folder + ".previous";
            if (fs::exists(folder))
              {
                fs::remove_all(previous);
                fs::rename(folder, previous);
              }
            fs::rename(temporary(folder), folder);
          }
        catch (const std::exception &e)
          {
            failure = e.what();
          }
      failure = Utilities::MPI::broadcast(comm, failure, 0);
      AssertThrow(failure.empty(),
                  ExcMessage("cannot finish the checkpoint " + folder + ": "
                             + failure));
    }



    std::string
    find(const std::string &folder)
    {
      namespace fs  = std::filesystem;
      const auto ok = [](const std::string &f) {
        return fs::exists(f + "/state.bin") && fs::exists(f + "/mesh");
      };
      if (ok(folder))
        return folder;
      if (ok(folder + ".previous"))
        return folder + ".previous";
      AssertThrow(false,
                  ExcMessage("--resume " + folder
                             + ": no complete checkpoint there (state.bin and "
                               "mesh), nor in "
                             + folder + ".previous."));
      return folder;
    }
  } // namespace checkpoint
} // namespace cellfront
