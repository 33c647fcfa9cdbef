#pragma once

#include <deal.II/base/index_set.h>

#include <deal.II/lac/trilinos_precondition.h>

#include <deal.II/dofs/dof_handler.h>

#include <vector>

class Epetra_RowMatrix;

namespace cellfront
{
  namespace flow
  {
    /**
     * Near-null space of the momentum operator for the AMG: the viscous term
     * 2 mu eps(u) : eps(v) vanishes for the rigid motions, dim translations
     * and dim (dim - 1) / 2 rotations. ML's smoothed aggregation needs all
     * of them: with the translations alone the AMG does not see a viscous
     * cell turn as a rigid body (12 instead of 10 iterations at level 5, 24
     * instead of 18 at a viscosity ratio of 100;
     * doc/benchmarks/momentum_solver.md).
     */
    template <int dim>
    struct RigidMotions
    {
      static constexpr unsigned int n_modes = dim + dim * (dim - 1) / 2;

      /// The modes at the support points of the vector-valued Lagrange
      /// element of `dof_handler`, on the locally owned dofs `owned`, one
      /// mode after the other (as ML takes them).
      static std::vector<double>
      on_owned_dofs(const dealii::DoFHandler<dim> &dof_handler,
                    const dealii::IndexSet        &owned);
    };

    /// ML smoothed aggregation for a momentum matrix: elliptic, two
    /// Chebyshev sweeps, the rigid motions `null_space` (RigidMotions) as
    /// its near-null space, at most `coarse_size` rows on the coarsest
    /// level. `higher_order_elements` for an element of degree above one;
    /// without `smoothed_aggregation`, plain aggregation (the tentative
    /// prolongator, not smoothed). ML keeps pointers to `matrix` and
    /// `null_space`.
    template <int dim>
    void
    initialize_momentum_amg(dealii::TrilinosWrappers::PreconditionAMG &amg,
                            const Epetra_RowMatrix                    &matrix,
                            std::vector<double> &null_space,
                            const unsigned int   coarse_size,
                            const bool           higher_order_elements,
                            const bool           smoothed_aggregation = true);
  } // namespace flow
} // namespace cellfront
