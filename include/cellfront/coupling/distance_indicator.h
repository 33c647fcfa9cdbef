#pragma once

#include <cellfront/coupling/indicator.h>
#include <cellfront/front/segment_grid.h>

#include <memory>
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
     * eps = 0).
     *
     * The material model asks for the same quadrature points several times a
     * step (momentum and pressure assembly), and the distance costs
     * O(markers) per point if done naively: values are computed once per
     * mesh cell and step, a cell whose centre lies farther than eps + half
     * its diameter from a front takes the centre's side for all its points,
     * and the distances come from the front's segments sorted into bins
     * (front::SegmentGrid: O(1) per point).
     */
    template <int dim>
    class DistanceIndicator : public Indicator<dim>
    {
    public:
      using typename Indicator<dim>::CellIterator;

      DistanceIndicator(const dealii::Triangulation<dim> &triangulation,
                        const double                      smoothing_width);
      ~DistanceIndicator() override;

      void
      update(const std::vector<front::Cell<dim>> &cells) override;

      void
      values(const CellIterator                    &cell,
             const std::vector<dealii::Point<dim>> &points,
             std::vector<double>                   &cytoplasm,
             std::vector<double>                   &nucleus) const override;

    private:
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

      const dealii::Triangulation<dim>    &triangulation;
      const double                         eps;
      const std::vector<front::Cell<dim>> *cells = nullptr;
      mutable std::vector<CachedCell>      cache;
      /// Per cell of the scene: its membrane's and (if any) its nucleus'
      /// segments in bins, built at the first evaluation after update().
      struct Grids
      {
        std::unique_ptr<front::SegmentGrid> membrane, nucleus;
        /// The fronts' bounding boxes (computed with the grids, not per
        /// cell).
        std::pair<dealii::Point<dim>, dealii::Point<dim>> membrane_box,
          nucleus_box;
      };
      mutable std::vector<Grids>  grids;
      boost::signals2::connection mesh_changed;
    };
  } // namespace coupling
} // namespace cellfront
