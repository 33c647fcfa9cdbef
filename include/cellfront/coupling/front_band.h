#pragma once

#include <cellfront/front/cell_population.h>
#include <cellfront/front/surface_cell.h>

#include <deal.II/distributed/tria.h>

#include <functional>
#include <vector>

#include <boost/signals2/connection.hpp>

namespace cellfront
{
  namespace coupling
  {
    /**
     * The band of finest cells around every front: the kernel's support plus
     * a margin. It refines the mesh to the finest level inside the band and
     * coarsens outside, and knows when the fronts have moved far enough
     * (half the margin) that the band must follow them. The fronts are those
     * of the dimension: the cells' polylines in 2D, their triangulated
     * membranes in 3D (a mesh cell is in the band when a vertex is within
     * the band's width plus half the longest edge of its centre).
     *
     * A contact zone may refine the band further where a front lies on a
     * wall: the gap between an adhering cell's membrane and the floor, with
     * its bonded microvilli, is thinner than the band's cells.
     */
    template <int dim>
    class FrontBand
    {
    public:
      using Fronts = front::CellsOf<dim>;

      /// The band's cells `levels` levels finer than its maximum level where
      /// they lie within `height` of a wall (`wall_height`: a point's
      /// distance from it) and within `height` of a front's marker that is
      /// itself within `height` of the wall. `levels` = 0: no zone.
      struct ContactZone
      {
        unsigned int                                      levels = 0;
        double                                            height = 0.;
        std::function<double(const dealii::Point<dim> &)> wall_height;
      };

      /// `width`: half-width of the band around a front (solver units);
      /// `margin`: the part of it beyond the kernel's support.
      /// `front_cell_weight`: in the partition over ranks, a cell within the
      /// kernel's support of a front counts as this many cells (1: the
      /// cells are balanced by number).
      FrontBand(const double       width,
                const double       margin,
                const unsigned int minimum_level,
                const unsigned int maximum_level,
                ContactZone        contact           = {},
                const double       front_cell_weight = 1.);

      /// From any mesh: refine the band to the maximum level (the contact
      /// zone beyond it) and coarsen elsewhere down to the minimum level, one
      /// pass per level.
      /// `around_mesh_change(true)` and `around_mesh_change(false)` run right
      /// before and after each mesh change (solution transfer).
      void
      fit(dealii::parallel::distributed::Triangulation<dim> &triangulation,
          const Fronts                                      &cells,
          const std::function<void(bool)> &around_mesh_change = {});

      /// After needs_fit(): move the band with the fronts, in one pass (and
      /// one more per contact level that refines the zone where it moved).
      void
      follow(dealii::parallel::distributed::Triangulation<dim> &triangulation,
             const Fronts                                      &cells,
             const std::function<void(bool)> &around_mesh_change);

      /// After a checkpoint's mesh is loaded: the fronts as they are now
      /// (what the last fit saw), and with `front_cell_weight` > 1 the mesh
      /// partitioned anew by them (a loaded mesh comes partitioned by the
      /// number of cells).
      void
      after_load(
        dealii::parallel::distributed::Triangulation<dim> &triangulation,
        const Fronts                                      &cells,
        const std::function<void(bool)>                   &around_mesh_change);

      /// True once a marker has moved by more than half the margin since the
      /// last fit().
      bool
      needs_fit(const Fronts &cells) const;

      /// The locally owned cells within the kernel's support of a front as of
      /// the last fit (the cells that `front_cell_weight` weighs).
      unsigned int
      n_locally_owned_front_cells(
        const dealii::parallel::distributed::Triangulation<dim> &triangulation)
        const;

      /// Passes of the last fit() (for the benchmarks).
      unsigned int
      last_passes() const
      {
        return passes;
      }

      /// Read or write where the fronts were at the last fit (checkpoints:
      /// cellfront/core/archive.h).
      template <class Archive>
      void
      serialize(Archive &ar)
      {
        ar(markers_at_fit);
      }

    private:
      /// Flag and change the mesh once; true if a cell was to be refined.
      /// `refine_only`: set no coarsening flags.
      bool
      pass(dealii::parallel::distributed::Triangulation<dim> &triangulation,
           const Fronts                                      &cells,
           const std::function<void(bool)> &around_mesh_change,
           const bool                       refine_only = false);
      /// Set refinement and coarsening flags (the fronts as near_front_at_fit
      /// has them); returns {any refine flag, any flag} over all ranks.
      std::pair<bool, bool>
      mark(dealii::parallel::distributed::Triangulation<dim> &triangulation,
           const Fronts                                      &cells,
           const bool refine_only) const;
      /// Is a point within a distance of one of the fronts? (O(1) per point,
      /// not O(markers).)
      using Proximity = std::function<bool(const dealii::Point<dim> &, double)>;
      Proximity
      proximity(const Fronts &cells) const;
      /// Is a mesh cell within the kernel's support of a front?
      bool
      is_front_cell(
        const typename dealii::Triangulation<dim>::cell_iterator &cell) const;
      /// The partition's weight of every cell, for the triangulation's
      /// `weight` signal (connected by fit()).
      void
      weigh_partition(
        dealii::parallel::distributed::Triangulation<dim> &triangulation);

      const double                    width, margin;
      const unsigned int              minimum_level, maximum_level;
      const ContactZone               contact;
      const double                    front_cell_weight;
      std::vector<dealii::Point<dim>> markers_at_fit;
      /// The fronts as of the last pass, for the partition's weights.
      Proximity                          near_front_at_fit;
      boost::signals2::scoped_connection weight_connection;
      unsigned int                       passes = 0;
    };
  } // namespace coupling
} // namespace cellfront
