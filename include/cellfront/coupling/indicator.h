#pragma once

#include <cellfront/core/plugin_registry.h>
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
     * flow's mesh. One implementation per file, which registers itself by
     * register_indicator() and is chosen by name (front coupling/indicator)
     * through create_indicator(). The cells are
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
      static constexpr int              dimension     = dim;
      const dealii::Triangulation<dim> *triangulation = nullptr;
      /// Half-width of the regularized delta's support (solver units).
      double support_radius = 0.;
      /// Half-width of a smoothed indicator's transition (solver units).
      double smoothing_width = 0.;
      /// The kernel, its width parameter h_e and its quadrature (for an
      /// indicator that spreads; null: the default kernel).
      std::shared_ptr<const DeltaKernel> kernel;
      double                             kernel_width      = 0.;
      unsigned int                       quadrature_points = 4;
      /// The channel's periodic directions (sides 2 d and 2 d + 1).
      std::vector<unsigned int> periodic_directions;
    };

    template <int dim>
    using IndicatorRegistry
      = core::PluginRegistry<Indicator<dim>, IndicatorSetup<dim>>;

    /// The indicators that have registered, in this dimension.
    template <int dim>
    IndicatorRegistry<dim> &
    indicators();

    /// Register the indicator `name` in 2D and 3D, made by
    /// `factory(setup)`, a generic lambda (IndicatorSetup<dim>::dimension
    /// gives it the dimension); for the initializer of a static constant in
    /// the indicator's .cc file.
    template <typename Factory>
    bool
    register_indicator(const std::string                           &name,
                       const std::string                           &description,
                       const Factory                               &factory,
                       const typename IndicatorRegistry<2>::Default is_default
                       = IndicatorRegistry<2>::Default::no)
    {
      indicators<2>().add(name, description, factory, is_default);
      return indicators<3>().add(name, description, factory, is_default);
    }

    /// The names create_indicator() knows (the same in 2D and 3D), as a
    /// Patterns::Selection string.
    std::string
    indicator_names();

    template <int dim>
    std::unique_ptr<Indicator<dim>>
    create_indicator(const std::string &name, const IndicatorSetup<dim> &setup);
  } // namespace coupling
} // namespace cellfront
