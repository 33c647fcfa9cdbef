// Checkpoints of a run (cellfront/core/checkpoint.h): when one is due,
// what state.bin holds, writing one and going on from one.

#include <cellfront/core/archive.h>
#include <cellfront/core/checkpoint.h>
#include <cellfront/core/error_message.h>
#include <cellfront/core/mesh_file.h>
#include <cellfront/core/output_check.h>

#include <deal.II/base/utilities.h>

#include <fstream>
#include <iomanip>

#include "run.h"

namespace cellfront
{
  namespace scene
  {
    using namespace dealii;

    template <int dim>
    bool
    Scene<dim>::Run::checkpoint_due()
    {
      const CheckpointParameters &c = scene.checkpoint;
      if (!c.enabled() || !going_on())
        return false;
      if (c.step_interval > 0 && clock.steps() % c.step_interval == 0)
        return true;
      if (c.wall_time_interval > 0)
        // Rank 0's clock decides for all.
        return Utilities::MPI::broadcast(scene.mpi_communicator,
                                         wall_clock.wall_time()
                                             - last_checkpoint_wall
                                           >= 60. * c.wall_time_interval,
                                         0);
      return false;
    }



    template <int dim>
    template <class Archive>
    void
    Scene<dim>::Run::serialize(Archive &ar)
    {
      // What must agree between the checkpoint and the scene resuming it,
      // at the head of state.bin with the format and program version.
      checkpoint::SceneSignature here;
      here.dimension  = dim;
      here.n_cells    = membranes ? membranes->cells().size() : 0;
      here.n_markers  = membranes ? membranes->n_markers() : 0;
      here.adhesion   = membranes && membranes->adhesion();
      here.front_band = band != nullptr;
      checkpoint::header(ar, here);

      solver->serialize_scalars(ar);
      ar(clock);
      // The membranes, their bonds and their diagnostics.
      if (membranes)
        ar(*membranes);
      if (band)
        ar(*band);
      ar(detachment);
      ar(fields, output_index);
    }



    template <int dim>
    void
    Scene<dim>::Run::write_checkpoint()
    {
      TimerOutput::Scope scope(timer, "checkpoint");
      const MPI_Comm     comm = scene.mpi_communicator;
      const std::string  folder
        = scene.checkpoint.folder(scene.control.output_directory);
      const std::string tmp = checkpoint::temporary(folder);
      checkpoint::begin(folder, comm);
      solver->prepare_for_serialization();
      save_mesh(triangulation, tmp + "/mesh");
      std::string failure;
      if (Utilities::MPI::this_mpi_process(comm) == 0)
        {
          {
            std::ofstream out(tmp + "/parameters.prm");
            out << scene.parameter_text;
            out.close();
            const bool info
              = checkpoint::write_info(tmp + "/info.txt",
                                       clock.steps(),
                                       solver->time(),
                                       scene.units.time_unit(),
                                       Utilities::MPI::n_mpi_processes(comm));
            if (!out || !info)
              failure = "cannot write '" + tmp
                        + (out ? "/info.txt" : "/parameters.prm") + "' ("
                        + last_system_error() + ")";
          }
          std::ofstream out(tmp + "/state.bin", std::ios::binary);
          OutArchive    ar(out);
          serialize(ar);
          out.close();
          if (!out)
            failure = "cannot write '" + tmp + "/state.bin' ("
                      + last_system_error() + ")";
        }
      failure = Utilities::MPI::broadcast(comm, failure, 0);
      AssertThrow(failure.empty(),
                  ExcMessage(failure
                             + "; the run stops (the files written before are "
                               "complete, the last complete checkpoint is the "
                               "one before)."));
      checkpoint::commit(folder, comm);
      // Go on from the checkpoint just written, as a run resumed from it
      // does: the mesh as loaded (its cells in p4est's order, which can
      // differ from the order refinement left them in, and with them the
      // dofs and the round-off of every sum), and the momentum matrix and
      // its AMG built afresh at the next step (reset_operators()).
      load_mesh_and_flow(folder);
      solver->reset_operators();
      last_checkpoint_wall = wall_clock.wall_time();
      scene.verbose_out << "checkpoint at step " << clock.steps() << " in "
                        << folder << std::endl;
    }



    template <int dim>
    void
    Scene<dim>::Run::load_mesh_and_flow(const std::string &folder)
    {
      // Triangulation::load() wants the coarse mesh alone (only a debug
      // build checks that). Loaded onto a refined mesh, the new cells also
      // took the places of the cells refinement had left, and their order,
      // and with it the round-off of every sum over cells, depended on the
      // mesh before: a resumed run differed from the uninterrupted one by
      // 1e-11 after eight steps. From the coarse mesh, both have the same.
      for (unsigned int pass = 0; triangulation.n_global_levels() > 1; ++pass)
        {
          AssertThrow(pass < 64,
                      ExcMessage("cannot coarsen the mesh back to the coarse "
                                 "mesh to load the checkpoint "
                                 + folder + "."));
          for (const auto &cell : triangulation.active_cell_iterators())
            if (cell->is_locally_owned())
              {
                cell->clear_refine_flag();
                if (cell->level() > 0)
                  cell->set_coarsen_flag();
              }
          triangulation.execute_coarsening_and_refinement();
        }
      triangulation.load(folder + "/mesh");
      solver->deserialize();
      // The loaded mesh is partitioned by the number of cells; the band may
      // weigh the fronts' cells (in the uninterrupted run as in the resumed
      // one, so that both continue on the same partition).
      if (band)
        band->after_load(triangulation,
                         membranes->cells(),
                         [this](const bool before) {
                           transfer_flow(before);
                         });
    }



    template <int dim>
    void
    Scene<dim>::Run::load_checkpoint(const std::string &folder)
    {
      {
        std::ifstream in(folder + "/state.bin", std::ios::binary);
        AssertThrow(in, ExcMessage("cannot read " + folder + "/state.bin."));
        InArchive ar(in);
        // The head first: another format or scene is refused before any of
        // the rest or the mesh is read.
        try
          {
            serialize(ar);
          }
        catch (const std::exception &e)
          {
            AssertThrow(false,
                        ExcMessage("--resume " + folder + ": "
                                   + error_message(e)));
          }
      }
      // After the scalars: the constraints take the Dirichlet values at the
      // restored time.
      load_mesh_and_flow(folder);
      if (membranes)
        membranes->resume(output_index);
      last_checkpoint_wall = wall_clock.wall_time();
      scene.pcout << "resumed from " << folder << " at step " << clock.steps()
                  << " (t = " << solver->time() << " ["
                  << scene.units.time_unit() << "]), "
                  << triangulation.n_global_active_cells() << " cells, "
                  << solver->n_dofs() << " dofs" << std::endl;
    }



    template bool
    Scene<2>::Run::checkpoint_due();
    template bool
    Scene<3>::Run::checkpoint_due();
    template void
    Scene<2>::Run::write_checkpoint();
    template void
    Scene<3>::Run::write_checkpoint();
    template void
    Scene<2>::Run::load_checkpoint(const std::string &);
    template void
    Scene<3>::Run::load_checkpoint(const std::string &);
  } // namespace scene
} // namespace cellfront
