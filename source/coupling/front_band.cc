#include <cellfront/coupling/front_band.h>
#include <cellfront/front/segment_grid.h>

#include <deal.II/base/mpi.h>

namespace cellfront
{
  namespace coupling
  {
    using namespace dealii;

    using front::all_markers;



    template <int dim>
    FrontBand<dim>::FrontBand(const double       width,
                              const double       margin,
                              const unsigned int minimum_level,
                              const unsigned int maximum_level)
      : width(width)
      , margin(margin)
      , minimum_level(minimum_level)
      , maximum_level(maximum_level)
    {}



    template <int dim>
    std::pair<bool, bool>
    FrontBand<dim>::mark(parallel::distributed::Triangulation<dim> &tria,
                         const std::vector<front::Cell<dim>>       &cells) const
    {
      bool refine = false, any = false;
      // Every front's box and its segments in bins of the band's width: a
      // cell centre then costs O(1), not O(markers).
      struct Indexed
      {
        std::pair<Point<dim>, Point<dim>> box;
        front::SegmentGrid                grid;
      };
      std::vector<Indexed> fronts;
      front::for_each_front(
        cells,
        [&](const front::Front<dim> &f, const front::MembraneMechanics &) {
          fronts.push_back(
            {f.bounding_box(), front::SegmentGrid(f.positions(), width)});
        });
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const Point<dim> centre = cell->center();
            const double     reach  = width + 0.5 * cell->diameter();
            const auto       near   = [&](const Indexed &f) {
              for (unsigned int d = 0; d < dim; ++d)
                if (centre[d] < f.box.first[d] - reach
                    || centre[d] > f.box.second[d] + reach)
                  return false;
              return std::abs(f.grid.signed_distance(centre, reach)) <= reach;
            };
            bool in_band = false;
            for (const auto &f : fronts)
              in_band = in_band || near(f);
            if (in_band && cell->level() < static_cast<int>(maximum_level))
              {
                cell->set_refine_flag();
                refine = any = true;
              }
            else if (!in_band
                     && cell->level() > static_cast<int>(minimum_level))
              {
                cell->set_coarsen_flag();
                any = true;
              }
          }
      const MPI_Comm comm = tria.get_communicator();
      return {Utilities::MPI::logical_or(refine, comm),
              Utilities::MPI::logical_or(any, comm)};
    }



    template <int dim>
    bool
    FrontBand<dim>::pass(parallel::distributed::Triangulation<dim> &tria,
                         const std::vector<front::Cell<dim>>       &cells,
                         const std::function<void(bool)> &around_mesh_change)
    {
      const auto [refine, any] = mark(tria, cells);
      if (any)
        {
          tria.prepare_coarsening_and_refinement();
          if (around_mesh_change)
            around_mesh_change(true);
          tria.execute_coarsening_and_refinement();
          if (around_mesh_change)
            around_mesh_change(false);
          ++passes;
        }
      markers_at_fit = all_markers(cells);
      return refine;
    }



    template <int dim>
    void
    FrontBand<dim>::fit(parallel::distributed::Triangulation<dim> &tria,
                        const std::vector<front::Cell<dim>>       &cells,
                        const std::function<void(bool)> &around_mesh_change)
    {
      // Every pass refines the band by one level; stop after the first pass
      // that had nothing left to refine (it coarsened what it could).
      passes = 0;
      for (unsigned int level = 0; level <= maximum_level; ++level)
        if (!pass(tria, cells, around_mesh_change))
          break;
    }



    template <int dim>
    void
    FrontBand<dim>::follow(parallel::distributed::Triangulation<dim> &tria,
                           const std::vector<front::Cell<dim>>       &cells,
                           const std::function<void(bool)> &around_mesh_change)
    {
      // The fronts moved less than the margin, so the cells entering the band
      // are one level below the finest (the 2:1 grading): one pass. More
      // passes make the mesh flip between two states, as the 2:1 balance
      // undoes part of the coarsening (measured on the default scene: in
      // every remesh the final mesh was the mesh after the first pass).
      passes = 0;
      pass(tria, cells, around_mesh_change);
    }



    template <int dim>
    bool
    FrontBand<dim>::needs_fit(const std::vector<front::Cell<dim>> &cells) const
    {
      const auto   x     = all_markers(cells);
      const double limit = 0.5 * margin;
      if (x.size() != markers_at_fit.size())
        return true;
      for (unsigned int m = 0; m < x.size(); ++m)
        if (x[m].distance(markers_at_fit[m]) > limit)
          return true;
      return false;
    }

    template class FrontBand<2>;
  } // namespace coupling
} // namespace cellfront
