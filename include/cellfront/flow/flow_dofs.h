#pragma once

#include <deal.II/base/index_set.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>

namespace cellfront
{
  namespace flow
  {
    template <int dim>
    class BoundaryConditions;

    /// The pressure increment's constraints on `dof_handler` (the pressure's
    /// mesh or a coarser one): hanging nodes, phi = 0 on the open sides,
    /// periodicity and, without an open side, one pinned dof.
    template <int dim>
    void
    make_increment_constraints(
      const dealii::DoFHandler<dim>     &dof_handler,
      const BoundaryConditions<dim>     &boundary_conditions,
      dealii::AffineConstraints<double> &constraints);

    /**
     * The Taylor-Hood spaces Q_k^dim / Q_{k-1} of the flow on one mesh: the
     * elements, both DoFHandlers, their owned and relevant dofs and the
     * constraints of the velocity, the pressure and the pressure increment.
     * The parts of the solver read them; only distribute() and
     * make_velocity_constraints() change them.
     */
    template <int dim>
    class FlowDoFs
    {
    public:
      using ActiveCell = typename dealii::DoFHandler<dim>::active_cell_iterator;

      FlowDoFs(dealii::parallel::distributed::Triangulation<dim> &triangulation,
               const BoundaryConditions<dim> &boundary_conditions,
               const unsigned int             velocity_degree);
      ~FlowDoFs();

      /// Distribute the dofs on the current mesh and make all constraints,
      /// the velocity's with the Dirichlet values at `time`.
      void
      distribute(const double time);

      /// The velocity constraints anew: hanging nodes, periodicity and the
      /// Dirichlet values at `time` (kept as they are if those values equal
      /// the ones of the last call on these dofs).
      void
      make_velocity_constraints(const double time);

      /// Sparsity patterns of the velocity and the pressure matrices, on the
      /// locally owned rows.
      void
      make_velocity_sparsity(
        dealii::TrilinosWrappers::SparsityPattern &sp) const;
      void
      make_pressure_sparsity(
        const dealii::AffineConstraints<double>   &constraints,
        dealii::TrilinosWrappers::SparsityPattern &sp) const;

      /// The pressure DoFHandler's iterator to the cell of a velocity one.
      ActiveCell
      pressure_cell(const ActiveCell &cell) const
      {
        return ActiveCell(&triangulation,
                          cell->level(),
                          cell->index(),
                          &pressure);
      }

      dealii::types::global_dof_index
      n_dofs() const
      {
        return velocity.n_dofs() + pressure.n_dofs();
      }

      MPI_Comm                                           mpi_communicator;
      dealii::parallel::distributed::Triangulation<dim> &triangulation;
      const BoundaryConditions<dim>                     &boundary_conditions;

      dealii::FESystem<dim>   fe_velocity;
      dealii::FE_Q<dim>       fe_pressure;
      dealii::DoFHandler<dim> velocity;
      dealii::DoFHandler<dim> pressure;

      dealii::IndexSet velocity_owned, velocity_relevant;
      dealii::IndexSet pressure_owned, pressure_relevant;

      /// Hanging nodes, Dirichlet values at the new time, periodicity.
      dealii::AffineConstraints<double> velocity_constraints;
      /// Hanging nodes, phi = 0 on open sides, periodicity.
      dealii::AffineConstraints<double> increment_constraints;
      /// Hanging nodes and periodicity (for p itself).
      dealii::AffineConstraints<double> pressure_constraints;

      /// Edge length of the smallest cells.
      double h_min = 1.;

    private:
      /// Whether velocity_constraints were made on the current dofs, and
      /// for which time (make_velocity_constraints() keeps them while the
      /// Dirichlet values stay the same).
      bool   velocity_constraints_made = false;
      double velocity_constraints_time = 0.;
    };
  } // namespace flow
} // namespace cellfront
