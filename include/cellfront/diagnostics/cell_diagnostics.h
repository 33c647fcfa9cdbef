#pragma once

#include <cellfront/adhesion/microvilli.h>
#include <cellfront/front/cell_population.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <fstream>
#include <string>
#include <vector>

#include <mpi.h>

namespace cellfront
{
  class Units;

  namespace diagnostics
  {
    /// Measures of one front.
    template <int dim>
    struct FrontMeasures
    {
      double             area;
      double             area_change; ///< area / reference area - 1
      dealii::Point<dim> centroid;
      double             D;
      double             theta;
      double             max_tension;

      template <class Archive>
      void
      serialize(Archive &ar)
      {
        ar(area, area_change, centroid, D, theta, max_tension);
      }
    };

    /// Optional profiles along the fronts, one entry per marker of all
    /// fronts in the order of front::membrane_forces() (empty: not
    /// written). Solver units.
    template <int dim>
    struct MarkerProfiles
    {
      std::vector<dealii::Tensor<1, dim>> adhesion_force;
      std::vector<double>                 fluid_tangential_stress;
    };

    template <int dim>
    FrontMeasures<dim>
    measure(const front::Front<dim> &f, const double *segment_tensions);

    /**
     * Writes what the cells do over time: the time series cells.csv (one row
     * per cell and output time: time in 1/k and ms, area and its drift,
     * centroid and its velocity, D, theta, maximum tension, for membrane and
     * nucleus), profiles along every membrane (arc length, position,
     * tension, elastic force, the fluid's tangential stress, and with
     * adhesion the adhesion force) as membrane-NNNNN.csv, the marker
     * coordinates in fronts.h5 (one group per output, one dataset per front)
     * and the fronts as VTK polylines (fronts-NNNNN.vtp, fronts.pvd) for
     * ParaView. Lengths in um, times in ms, tensions and forces per depth in
     * uN/m in physical mode; solver units otherwise. Rank 0 writes; the
     * write functions are collective (a failure stops every rank).
     */
    template <int dim>
    class CellDiagnostics
    {
    public:
      /// Rank 0 of `comm` writes; a write that fails stops every rank
      /// with a message naming the file and the cause.
      CellDiagnostics(const std::string &directory,
                      const Units       &units,
                      const MPI_Comm     comm,
                      const bool         resume = false);

      /// One row per cell in cells.csv; `tensions` of every segment of all
      /// fronts (front::membrane_forces()); `adhesion` (one summary per
      /// cell, or empty) adds the bond columns.
      void
      write_time_series(const double                         time,
                        const std::vector<front::Cell<dim>> &cells,
                        const std::vector<double>           &tensions,
                        const std::vector<adhesion::MicrovilliSummary> &adhesion
                        = {});

      /// Profiles, HDF5 and VTK of the fronts at output number `index`, with
      /// the tensions and total marker forces of the fronts as they are.
      /// With `last_good` (the state a failed run went back to) the files
      /// are membrane-last-good.csv, fronts-last-good.h5 and
      /// fronts-last-good.vtp, outside the time series.
      void
      write_fronts(const unsigned int                         index,
                   const double                               time,
                   const std::vector<front::Cell<dim>>       &cells,
                   const std::vector<double>                 &tensions,
                   const std::vector<dealii::Tensor<1, dim>> &forces,
                   const MarkerProfiles<dim>                 &extra = {},
                   const bool last_good                             = false);

      /// Measures of every cell's membrane at the last time series row.
      const std::vector<FrontMeasures<dim>> &
      last() const
      {
        return last_membrane;
      }

      /// Read or write what the time series and the front files need to
      /// go on (checkpoints: cellfront/core/archive.h): the last measures,
      /// the centroids for the velocities, the ParaView records and the
      /// length of cells.csv at this point.
      template <class Archive>
      void
      serialize(Archive &ar)
      {
        if (!Archive::is_loading && root)
          csv_bytes = static_cast<unsigned long long>(csv.tellp());
        ar(last_membrane,
           previous_centroids,
           velocities,
           previous_time,
           pvd_records,
           csv_bytes);
      }

      /// After reading a checkpoint (constructed with `resume`): cut
      /// cells.csv back to its length at the checkpoint and append from
      /// there, and remove from fronts.h5 the outputs numbered
      /// `next_output` and later (a killed run may have written them).
      void
      resume(const unsigned int next_output);

    private:
      /// write_fronts() on rank 0; throws "FILE\nCAUSE" on a failure.
      void
      write_front_files(const unsigned int                         index,
                        const double                               time,
                        const std::vector<front::Cell<dim>>       &cells,
                        const std::vector<double>                 &tensions,
                        const std::vector<dealii::Tensor<1, dim>> &forces,
                        const MarkerProfiles<dim>                 &extra,
                        const bool                                 last_good);

      std::string                                 directory;
      const Units                                &units;
      MPI_Comm                                    comm;
      bool                                        root;
      std::ofstream                               csv;
      std::vector<FrontMeasures<dim>>             last_membrane;
      std::vector<dealii::Point<dim>>             previous_centroids;
      std::vector<dealii::Tensor<1, dim>>         velocities;
      double                                      previous_time = 0.;
      std::vector<std::pair<double, std::string>> pvd_records;
      unsigned long long                          csv_bytes = 0;
    };
  } // namespace diagnostics
} // namespace cellfront
