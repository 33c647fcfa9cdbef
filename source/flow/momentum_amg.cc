#include <cellfront/flow/momentum_amg.h>

#include <deal.II/base/quadrature.h>

#include <deal.II/fe/fe_values.h>

#include <memory>

#include <Epetra_MultiVector.h>
#include <Epetra_RowMatrix.h>
#include <Teuchos_ParameterList.hpp>

namespace cellfront
{
  namespace flow
  {
    using namespace dealii;

    template <int dim>
    std::vector<double>
    RigidMotions<dim>::on_owned_dofs(const DoFHandler<dim> &dof_handler,
                                     const IndexSet        &owned)
    {
      const FiniteElement<dim> &fe      = dof_handler.get_fe();
      const unsigned int        n_local = owned.n_elements();
      std::vector<double>       modes(n_modes * n_local, 0.);

      const Quadrature<dim> support(fe.get_unit_support_points());
      FEValues<dim>         fe_values(fe, support, update_quadrature_points);
      const unsigned int    n = fe.n_dofs_per_cell();
      std::vector<types::global_dof_index> indices(n);
      for (const auto &cell : dof_handler.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            cell->get_dof_indices(indices);
            for (unsigned int k = 0; k < n; ++k)
              if (owned.is_element(indices[k]))
                {
                  // Row of the dof in the matrix's (contiguous) local rows.
                  const auto         row = owned.index_within_set(indices[k]);
                  const unsigned int c = fe.system_to_component_index(k).first;
                  const Point<dim>  &x = fe_values.quadrature_point(k);
                  modes[c * n_local + row] = 1.;
                  // Rotation r in the plane of the axes (a, b): the velocity
                  // (-x_b, x_a) in those components.
                  unsigned int r = 0;
                  for (unsigned int a = 0; a < dim; ++a)
                    for (unsigned int b = a + 1; b < dim; ++b, ++r)
                      modes[(dim + r) * n_local + row] = (c == a ? -x[b] :
                                                          c == b ? x[a] :
                                                                   0.);
                }
          }
      return modes;
    }



    template <int dim>
    void
    initialize_momentum_amg(TrilinosWrappers::PreconditionAMG &amg,
                            const Epetra_RowMatrix            &matrix,
                            std::vector<double>               &null_space,
                            const unsigned int                 coarse_size,
                            const bool higher_order_elements,
                            const bool smoothed_aggregation)
    {
      TrilinosWrappers::PreconditionAMG::AdditionalData data;
      data.elliptic              = true;
      data.higher_order_elements = higher_order_elements;
      data.smoother_sweeps       = 2;
      data.aggregation_threshold = 0.02;

      Teuchos::ParameterList              list;
      std::unique_ptr<Epetra_MultiVector> unused_modes;
      data.set_parameters(list, unused_modes, matrix);
      list.set("null space: type", "pre-computed");
      list.set("null space: dimension",
               static_cast<int>(RigidMotions<dim>::n_modes));
      list.set("null space: vectors", null_space.data());
      // deal.II writes the list; checking it against ML's valid parameters
      // on every build is pure overhead.
      list.set("ML validate parameter list", false);
      list.set("coarse: max size", static_cast<int>(coarse_size));
      if (!smoothed_aggregation)
        list.set("aggregation: damping factor", 0.);
      amg.initialize(matrix, list);
    }

    template struct RigidMotions<2>;
    template struct RigidMotions<3>;
    template void
    initialize_momentum_amg<2>(TrilinosWrappers::PreconditionAMG &,
                               const Epetra_RowMatrix &,
                               std::vector<double> &,
                               const unsigned int,
                               const bool,
                               const bool);
    template void
    initialize_momentum_amg<3>(TrilinosWrappers::PreconditionAMG &,
                               const Epetra_RowMatrix &,
                               std::vector<double> &,
                               const unsigned int,
                               const bool,
                               const bool);
  } // namespace flow
} // namespace cellfront
