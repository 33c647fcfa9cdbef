#pragma once

#include <cellfront/front/cell_population.h>

#include <deal.II/lac/trilinos_vector.h>

#include <deal.II/dofs/dof_handler.h>

#include <vector>

namespace cellfront
{
  namespace diagnostics
  {
    /**
     * The outer fluid's tangential stress t . mu0 (grad u + grad u^T) n at
     * every marker of all fronts (order of front::membrane_forces()),
     * evaluated exactly (point evaluation of grad u_h) on the outward vertex
     * normal at `offset` from the front, where the regularized force no
     * longer acts (the kernel's support radius). Probes are kept inside the
     * channel (y > 0). Collective; `velocity` is ghosted.
     */
    template <int dim>
    std::vector<double>
    fluid_tangential_stress(
      const dealii::DoFHandler<dim>               &velocity_dofs,
      const dealii::TrilinosWrappers::MPI::Vector &velocity,
      const std::vector<front::Cell<dim>>         &cells,
      const double                                 offset,
      const double                                 plasma_viscosity);
  } // namespace diagnostics
} // namespace cellfront
