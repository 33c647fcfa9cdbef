#pragma once

#include <cellfront/front/surface_cell.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <fstream>
#include <string>
#include <utility>
#include <vector>

namespace cellfront
{
  class Units;

  namespace adhesion
  {
    struct MicrovilliSummary;
  }

  namespace diagnostics
  {
    /// What the diagnostics measure of one 3D membrane (solver units).
    struct SurfaceMeasures
    {
      double           volume        = 0.;
      double           volume_change = 0.;
      double           area_change   = 0.;
      dealii::Point<3> centroid;
      /// Of the ellipsoid with the same volume moments: the Taylor
      /// deformation D12 and inclination theta in the x-y (shear) plane,
      /// and the semi-axes, largest first.
      double                D     = 0.;
      double                theta = 0.;
      std::array<double, 3> semi_axes{};
      /// (L - B) / (L + B) of the contour in the plane z = z_c, the measure
      /// of boundary-integral papers (front::shear_plane_profile()).
      double profile_D = 0.;

      template <class Archive>
      void
      serialize(Archive &ar)
      {
        ar(volume, volume_change, area_change, centroid, D, theta);
        ar(semi_axes[0], semi_axes[1], semi_axes[2], profile_D);
      }
    };

    SurfaceMeasures
    measure(const front::ElasticSurface &surface);

    /**
     * The 3D cells' diagnostics: the time series cells.csv (volume and its
     * change, area change, centroid, D12, theta and the semi-axes, the
     * shear-plane profile's D, one row per cell and step; with adhesion the
     * bonds, the edges and footprint of the bonded microvilli and the contact
     * area; with nuclei, each nucleus's volume change, centroid, D12 and
     * theta) and the membranes, nuclei's too, as ParaView files
     * (membrane-NNNN.vtp with the vertex forces, membranes.pvd).
     * Lengths in um in physical mode. Rank 0 writes; a failed write stops every
     * rank.
     */
    class SurfaceDiagnostics
    {
    public:
      /// With `resume`, cells.csv is not started: resume() reopens it.
      SurfaceDiagnostics(const std::string &directory,
                         const Units       &units,
                         const MPI_Comm     comm,
                         const bool         with_adhesion,
                         const bool         with_nuclei,
                         const bool         resume = false);

      /// After serialize() has read a checkpoint: cut cells.csv back to its
      /// length at the checkpoint (the rows after it are written again) and
      /// append from there.
      void
      resume();

      /// Read or write what the time series and the membrane files need to
      /// go on (checkpoints: cellfront/core/archive.h).
      template <class Archive>
      void
      serialize(Archive &ar)
      {
        if (!Archive::is_loading && root)
          csv_bytes = static_cast<unsigned long long>(csv.tellp());
        ar(last_measures, last_nucleus_measures, pvd_records, csv_bytes);
      }

      /// `adhesion`: one summary per cell, or empty without adhesion.
      void
      write_time_series(
        const double                                    time,
        const std::vector<front::SurfaceCell>          &cells,
        const std::vector<adhesion::MicrovilliSummary> &adhesion);

      /// The membranes at output `index`; `last_good` writes
      /// membrane-last-good.vtp instead (not in the .pvd).
      void
      write_surfaces(const unsigned int                       index,
                     const double                             time,
                     const std::vector<front::SurfaceCell>   &cells,
                     const std::vector<dealii::Tensor<1, 3>> &forces,
                     const std::vector<dealii::Tensor<1, 3>> &bond_forces,
                     const bool                               last_good);

      /// The measures of the last write_time_series().
      const std::vector<SurfaceMeasures> &
      last() const
      {
        return last_measures;
      }
      /// Of the nuclei (one per cell, with nuclei; empty without).
      const std::vector<SurfaceMeasures> &
      last_nuclei() const
      {
        return last_nucleus_measures;
      }

    private:
      const std::string                           directory;
      const Units                                &units;
      const MPI_Comm                              comm;
      const bool                                  root;
      std::ofstream                               csv;
      const bool                                  with_adhesion;
      const bool                                  with_nuclei;
      std::vector<SurfaceMeasures>                last_measures;
      std::vector<SurfaceMeasures>                last_nucleus_measures;
      std::vector<std::pair<double, std::string>> pvd_records;
      unsigned long long                          csv_bytes = 0;
    };
  } // namespace diagnostics
} // namespace cellfront
