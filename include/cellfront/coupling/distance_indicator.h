#pragma once

#include <cellfront/coupling/indicator.h>
#include <cellfront/front/segment_grid.h>
#include <cellfront/front/triangle_grid.h>

#include <memory>
#include <type_traits>
#include <vector>

#include <boost/signals2/connection.hpp>

namespace cellfront
{
  namespace coupling
  {
    /**
     * Indicators from the signed distance to each front: a smoothed
     * Heaviside H(-d) over [-eps, eps] ('smoothed distance', eps = the
     * kernel's support radius), or the sharp inside test ('sharp distance',
     * eps = 0). In 2D the fronts are the cells' polylines, in 3D their
     * triangulated membranes.
     *
     * The material model asks for the same quadrature points several times a
     * step (momentum and pressure assembly), and the distance costs
     * O(markers) per point if done naively: values are computed once per
     * mesh cell and step, a cell whose centre lies farther than eps + half
     * its diameter from a front takes the centre's side for all its points,
     * and the distances come from the front's segments (triangles) sorted
     * into bins (front::SegmentGrid, front::TriangleGrid: O(1) per point).
     */
    template <int dim>
    class DistanceIndicator : public Indicator<dim>
    {
    public:
      using typename Indicator<dim>::CellIterator;
      using typename Indicator<dim>::Cells;

      DistanceIndicator(const dealii::Triangulation<dim> &triangulation,
                        const double                      smoothing_width);
      ~DistanceIndicator() override;

      void
      update(const Cells &cells) override;

      void
      values(const CellIterator                    &cell,
             const std::vector<dealii::Point<dim>> &points,
             std::vector<double>                   &cytoplasm,
             std::vector<double>                   &nucleus) const override;

    private:
      using Grid
        = std::conditional_t<dim == 2, front::SegmentGrid, front::TriangleGrid>;

      void
      evaluate(const CellIterator                    &cell,
               const std::vector<dealii::Point<dim>> &points,
               std::vector<double>                   &cytoplasm,
               std::vector<double>                   &nucleus) const;

      struct CachedCell
      {
        std::vector<dealii::Point<dim>> points;
        std::vector<double>             cytoplasm, nucleus;
      };

      const dealii::Triangulation<dim> &triangulation;
      const double                      eps;
      mutable std::vector<CachedCell>   cache;
      /// The fronts' segments (triangles) in bins, for the last update():
      /// every membrane, and every nucleus.
      std::vector<std::unique_ptr<Grid>> membranes, nuclei;
      bool                               updated = false;
      boost::signals2::connection        mesh_changed;
    };
  } // namespace coupling
} // namespace cellfront
