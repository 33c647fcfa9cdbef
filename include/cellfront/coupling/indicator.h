#pragma once

#include <cellfront/coupling/delta_kernel.h>
#include <cellfront/front/cell_population.h>
#include <cellfront/front/surface_cell.h>

#include <deal.II/base/point.h>

#include <deal.II/grid/tria.h>

#include <memory>
#include <string>
#include <vector>

namespace cellfront
{
  namespace coupling
  {
    /**
     * How the material fields see the cells: indicator functions of the
     * cytoplasm and of the nucleus (1 inside, 0 outside) at points of the
     * flow's mesh. One implementation per file, chosen by name
     * (front coupling/indicator) through create_indicator(). The cells are
     * those of the dimension: polylines in 2D, triangulated membranes in 3D,
     * each with its nucleus if it has one.
     */
    template <int dim>
    class Indicator
    {
    public:
      using CellIterator =
        typename dealii::Triangulation<dim>::active_cell_iterator;
      using Cells = front::CellsOf<dim>;

      virtual ~Indicator() = default;

      /// The fronts moved: prepare the values for this position of the
      /// fronts. Collective.
      virtual void
      update(const Cells &cells)
        = 0;

      /// I_cytoplasm and I_nucleus at points of one locally owned mesh cell,
      /// for the fronts of the last update().
      virtual void
      values(const CellIterator                    &cell,
             const std::vector<dealii::Point<dim>> &points,
             std::vector<double>                   &cytoplasm,
             std::vector<double>                   &nucleus) const = 0;
    };

    /// What an indicator may need to know of the flow's discretization.
    template <int dim>
    struct IndicatorSetup
    {
      const dealii::Triangulation<dim> *triangulation = nullptr;
      /// Half-width of the regularized delta's support (solver units).
      double support_radius = 0.;
      /// The kernel, its width parameter h_e and its quadrature (Poisson
      /// indicator; null: the cosine kernel).
      std::shared_ptr<const DeltaKernel> kernel;
      double                             kernel_width      = 0.;
      unsigned int                       quadrature_points = 4;
      /// The channel's periodic directions (sides 2 d and 2 d + 1).
      std::vector<unsigned int> periodic_directions;
    };

    /// The names create_indicator() knows, as a Patterns::Selection string.
    std::string
    indicator_names();

    template <int dim>
    std::unique_ptr<Indicator<dim>>
    create_indicator(const std::string &name, const IndicatorSetup<dim> &setup);
  } // namespace coupling
} // namespace cellfront
