#include <cellfront/coupling/front_band.h>
#include <cellfront/front/segment_grid.h>

#include <deal.II/base/mpi.h>

#include <array>
#include <cmath>
#include <memory>
#include <unordered_map>

namespace cellfront
{
  namespace coupling
  {
    using namespace dealii;

    namespace
    {
      std::vector<Point<2>>
      all_markers(const std::vector<front::Cell<2>> &cells)
      {
        return front::all_markers(cells);
      }

      std::vector<Point<3>>
      all_markers(const std::vector<front::SurfaceCell> &cells)
      {
        return front::all_vertices(cells);
      }

      /// The longest edge of the fronts: every point of a front lies within
      /// half of it of a marker.
      double
      longest_edge(const std::vector<front::Cell<2>> &cells)
      {
        double longest = 0.;
        front::for_each_front(cells,
                              [&](const front::Front<2> &f,
                                  const front::MembraneMechanics &) {
                                for (unsigned int k = 0; k < f.n_markers(); ++k)
                                  longest
                                    = std::max(longest, f.segment(k).norm());
                              });
        return longest;
      }

      double
      longest_edge(const std::vector<front::SurfaceCell> &cells)
      {
        double longest = 0.;
        for (const auto &c : cells)
          longest = std::max(longest, c.membrane.longest_edge());
        return longest;
      }

      /// Points in square (cubic) bins of edge `bin`: is a point within
      /// `reach` of one of them, in O(1).
      template <int dim>
      class PointBins
      {
      public:
        PointBins(const std::vector<Point<dim>> &x, const double bin)
          : h(bin)
        {
          for (unsigned int m = 0; m < x.size(); ++m)
            bins[key(x[m])].push_back(x[m]);
        }

        bool
        near(const Point<dim> &p, const double reach) const
        {
          const int  n  = static_cast<int>(std::ceil(reach / h));
          const int  nk = dim == 3 ? n : 0;
          const auto c  = index(p);
          for (int i = -n; i <= n; ++i)
            for (int j = -n; j <= n; ++j)
              for (int k = -nk; k <= nk; ++k)
                {
                  const auto b = bins.find(pack(c[0] + i, c[1] + j, c[2] + k));
                  if (b != bins.end())
                    for (const auto &x : b->second)
                      if (x.distance_square(p) <= reach * reach)
                        return true;
                }
          return false;
        }

      private:
        std::array<long, 3>
        index(const Point<dim> &p) const
        {
          std::array<long, 3> c{{0, 0, 0}};
          for (unsigned int d = 0; d < dim; ++d)
            c[d] = static_cast<long>(std::floor(p[d] / h));
          return c;
        }
        static long
        pack(const long i, const long j, const long k)
        {
          // 2^20 bins per direction around the origin: far beyond any mesh.
          return ((i + (1L << 19)) << 40) | ((j + (1L << 19)) << 20)
                 | (k + (1L << 19));
        }
        long
        key(const Point<dim> &p) const
        {
          const auto c = index(p);
          return pack(c[0], c[1], c[2]);
        }

        double                                            h;
        std::unordered_map<long, std::vector<Point<dim>>> bins;
      };
    } // namespace



    template <int dim>
    FrontBand<dim>::FrontBand(const double       width,
                              const double       margin,
                              const unsigned int minimum_level,
                              const unsigned int maximum_level,
                              ContactZone        contact,
                              const double       front_cell_weight)
      : width(width)
      , margin(margin)
      , minimum_level(minimum_level)
      , maximum_level(maximum_level)
      , contact(std::move(contact))
      , front_cell_weight(front_cell_weight)
    {}



    template <int dim>
    typename FrontBand<dim>::Proximity
    FrontBand<dim>::proximity(const Fronts &cells) const
    {
      if constexpr (dim == 2)
        {
          // Every front's box and its segments in bins of the band's width.
          struct Indexed
          {
            std::pair<Point<dim>, Point<dim>> box;
            front::SegmentGrid                grid;
          };
          auto fronts = std::make_shared<std::vector<Indexed>>();
          front::for_each_front(
            cells,
            [&](const front::Front<dim> &f, const front::MembraneMechanics &) {
              fronts->push_back(
                {f.bounding_box(), front::SegmentGrid(f.positions(), width)});
            });
          return [fronts](const Point<dim> &centre, const double reach) {
            for (const auto &f : *fronts)
              {
                bool outside = false;
                for (unsigned int d = 0; d < dim; ++d)
                  outside = outside || centre[d] < f.box.first[d] - reach
                            || centre[d] > f.box.second[d] + reach;
                if (!outside
                    && std::abs(f.grid.signed_distance(centre, reach)) <= reach)
                  return true;
              }
            return false;
          };
        }
      else
        {
          // A vertex within reach plus half the longest edge: every point of
          // the surface within reach has one.
          const double longest = longest_edge(cells);
          auto         bins
            = std::make_shared<PointBins<dim>>(all_markers(cells), width);
          return [bins, longest](const Point<dim> &centre, const double reach) {
            return bins->near(centre, reach + 0.5 * longest);
          };
        }
    }



    template <int dim>
    bool
    FrontBand<dim>::is_front_cell(
      const typename Triangulation<dim>::cell_iterator &cell) const
    {
      // The kernel's support: the band without its margin.
      return near_front_at_fit
             && near_front_at_fit(cell->center(),
                                  width - margin + 0.5 * cell->diameter());
    }



    template <int dim>
    void
    FrontBand<dim>::weigh_partition(
      parallel::distributed::Triangulation<dim> &tria)
    {
      if (front_cell_weight == 1. || weight_connection.connected())
        return;
      // Integer weights: a cell 1000, a front's cell 1000 times the weight.
      const unsigned int front_cell
        = static_cast<unsigned int>(std::lround(1000. * front_cell_weight));
      // A cell to be refined stands for each of its children, a cell to be
      // coarsened for its parent: both judged by the cell given.
      weight_connection = tria.signals.weight.connect(
        [this,
         front_cell](const typename Triangulation<dim>::cell_iterator &cell,
                     const typename Triangulation<dim>::CellStatus) {
          return is_front_cell(cell) ? front_cell : 1000u;
        });
    }



    template <int dim>
    unsigned int
    FrontBand<dim>::n_locally_owned_front_cells(
      const parallel::distributed::Triangulation<dim> &tria) const
    {
      unsigned int n = 0;
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned() && is_front_cell(cell))
          ++n;
      return n;
    }



    template <int dim>
    std::pair<bool, bool>
    FrontBand<dim>::mark(parallel::distributed::Triangulation<dim> &tria,
                         const Fronts                              &cells,
                         const bool refine_only) const
    {
      bool             refine = false, any = false;
      const Proximity &near_front = near_front_at_fit;
      // The contact zone: within its height of the wall and of a marker
      // near the wall. Both reach half the margin further, as far as the
      // markers may move before the next fit.
      std::function<bool(const Point<dim> &, double)> in_contact;
      if (contact.levels > 0)
        {
          const double            slack = 0.5 * margin;
          std::vector<Point<dim>> low;
          for (const auto &x : all_markers(cells))
            if (contact.wall_height(x) <= contact.height + slack)
              low.push_back(x);
          auto         bins = std::make_shared<PointBins<dim>>(low, width);
          const double reach
            = contact.height + slack + 0.5 * longest_edge(cells);
          in_contact = [this, bins, reach](const Point<dim> &centre,
                                           const double      half_cell) {
            return contact.wall_height(centre) <= contact.height + half_cell
                   && bins->near(centre, reach + half_cell);
          };
        }
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const double half_cell = 0.5 * cell->diameter();
            const bool in_band = near_front(cell->center(), width + half_cell);
            const unsigned int target
              = !in_band ? minimum_level :
                in_contact && in_contact(cell->center(), half_cell) ?
                           maximum_level + contact.levels :
                           maximum_level;
            const int level = cell->level();
            if (level < static_cast<int>(target))
              {
                cell->set_refine_flag();
                refine = any = true;
              }
            else if (!refine_only && level > static_cast<int>(target))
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
                         const Fronts                              &cells,
                         const std::function<void(bool)> &around_mesh_change,
                         const bool                       refine_only)
    {
      near_front_at_fit        = proximity(cells);
      const auto [refine, any] = mark(tria, cells, refine_only);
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
                        const Fronts                              &cells,
                        const std::function<void(bool)> &around_mesh_change)
    {
      // Every pass refines the band by one level; stop after the first pass
      // that had nothing left to refine (it coarsened what it could).
      weigh_partition(tria);
      passes = 0;
      for (unsigned int level = 0; level <= maximum_level + contact.levels;
           ++level)
        if (!pass(tria, cells, around_mesh_change))
          break;
    }



    template <int dim>
    void
    FrontBand<dim>::follow(parallel::distributed::Triangulation<dim> &tria,
                           const Fronts                              &cells,
                           const std::function<void(bool)> &around_mesh_change)
    {
      // The fronts moved less than the margin, so the cells entering the band
      // are one level below the finest (the 2:1 grading): one pass. More
      // passes make the mesh flip between two states, as the 2:1 balance
      // undoes part of the coarsening (measured on the default scene: in
      // every remesh the final mesh was the mesh after the first pass).
      // Cells entering the contact zone are at the band's level: one more
      // pass per contact level refines them, and coarsens nothing, so that
      // it does not undo the first pass.
      passes       = 0;
      bool refined = pass(tria, cells, around_mesh_change);
      for (unsigned int level = 0; refined && level < contact.levels; ++level)
        refined = pass(tria, cells, around_mesh_change, true);
    }



    template <int dim>
    void
    FrontBand<dim>::after_load(
      parallel::distributed::Triangulation<dim> &tria,
      const Fronts                              &cells,
      const std::function<void(bool)>           &around_mesh_change)
    {
      near_front_at_fit = proximity(cells);
      if (front_cell_weight == 1.)
        return;
      if (around_mesh_change)
        around_mesh_change(true);
      tria.repartition();
      if (around_mesh_change)
        around_mesh_change(false);
    }



    template <int dim>
    bool
    FrontBand<dim>::needs_fit(const Fronts &cells) const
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
    template class FrontBand<3>;
  } // namespace coupling
} // namespace cellfront
