#include <cellfront/flow/boundary_conditions.h>
#include <cellfront/flow/flow_dofs.h>

#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_tools.h>

#include <deal.II/dofs/dof_tools.h>

#include <cmath>

namespace cellfront
{
  namespace flow
  {
    using namespace dealii;

    template <int dim>
    FlowDoFs<dim>::FlowDoFs(
      parallel::distributed::Triangulation<dim> &triangulation,
      const BoundaryConditions<dim>             &boundary_conditions,
      const unsigned int                         velocity_degree)
      : mpi_communicator(triangulation.get_communicator())
      , triangulation(triangulation)
      , boundary_conditions(boundary_conditions)
      , fe_velocity(FE_Q<dim>(velocity_degree), dim)
      , fe_pressure(velocity_degree - 1)
      , velocity(triangulation)
      , pressure(triangulation)
    {}



    template <int dim>
    FlowDoFs<dim>::~FlowDoFs()
    {
      velocity.clear();
      pressure.clear();
    }



    template <int dim>
    void
    make_increment_constraints(
      const DoFHandler<dim>         &dof_handler,
      const BoundaryConditions<dim> &boundary_conditions,
      AffineConstraints<double>     &constraints)
    {
      IndexSet relevant;
      DoFTools::extract_locally_relevant_dofs(dof_handler, relevant);
      constraints.clear();
      constraints.reinit(relevant);
      DoFTools::make_hanging_node_constraints(dof_handler, constraints);
      boundary_conditions.make_pressure_constraints(dof_handler, constraints);
      if (boundary_conditions.pressure_has_null_space())
        {
          // Pin one unconstrained dof. With a right-hand side orthogonal to
          // the constants (see PressureProjection) this gives the singular
          // system's solution up to a constant, but CG then works on a
          // definite matrix and does not stagnate.
          const MPI_Comm          communicator = dof_handler.get_communicator();
          types::global_dof_index pinned       = numbers::invalid_dof_index;
          if (Utilities::MPI::this_mpi_process(communicator) == 0)
            for (const auto i : dof_handler.locally_owned_dofs())
              if (!constraints.is_constrained(i))
                {
                  pinned = i;
                  break;
                }
          pinned = Utilities::MPI::broadcast(communicator, pinned, 0);
          if (relevant.is_element(pinned))
            constraints.add_line(pinned);
        }
      constraints.close();
    }



    template <int dim>
    void
    FlowDoFs<dim>::distribute(const double time)
    {
      velocity.distribute_dofs(fe_velocity);
      pressure.distribute_dofs(fe_pressure);
      velocity_owned = velocity.locally_owned_dofs();
      pressure_owned = pressure.locally_owned_dofs();
      DoFTools::extract_locally_relevant_dofs(velocity, velocity_relevant);
      DoFTools::extract_locally_relevant_dofs(pressure, pressure_relevant);

      velocity_constraints_made = false;
      make_velocity_constraints(time);

      pressure_constraints.clear();
      pressure_constraints.reinit(pressure_relevant);
      DoFTools::make_hanging_node_constraints(pressure, pressure_constraints);
      for (const unsigned int d : boundary_conditions.periodic_directions())
        DoFTools::make_periodicity_constraints(pressure,
                                               2 * d,
                                               2 * d + 1,
                                               d,
                                               pressure_constraints);
      pressure_constraints.close();

      make_increment_constraints(pressure,
                                 boundary_conditions,
                                 increment_constraints);

      h_min
        = GridTools::minimal_cell_diameter(triangulation) / std::sqrt(1. * dim);
    }



    template <int dim>
    void
    FlowDoFs<dim>::make_velocity_constraints(const double time)
    {
      // On the same dofs with the same Dirichlet values (a steady inflow),
      // the constraints of the last call hold.
      if (velocity_constraints_made
          && boundary_conditions
               .velocity_values_equal(velocity_constraints_time, time))
        return;
      velocity_constraints_made = true;
      velocity_constraints_time = time;
      velocity_constraints.clear();
      velocity_constraints.reinit(velocity_relevant);
      DoFTools::make_hanging_node_constraints(velocity, velocity_constraints);
      boundary_conditions.make_velocity_constraints(velocity,
                                                    time,
                                                    velocity_constraints);
      velocity_constraints.close();
    }



    template <int dim>
    void
    FlowDoFs<dim>::make_velocity_sparsity(
      TrilinosWrappers::SparsityPattern &sp) const
    {
      sp.reinit(velocity_owned,
                velocity_owned,
                velocity_relevant,
                mpi_communicator);
      DoFTools::make_sparsity_pattern(velocity,
                                      sp,
                                      velocity_constraints,
                                      false,
                                      Utilities::MPI::this_mpi_process(
                                        mpi_communicator));
      sp.compress();
    }



    template <int dim>
    void
    FlowDoFs<dim>::make_pressure_sparsity(
      const AffineConstraints<double>   &constraints,
      TrilinosWrappers::SparsityPattern &sp) const
    {
      sp.reinit(pressure_owned,
                pressure_owned,
                pressure_relevant,
                mpi_communicator);
      DoFTools::make_sparsity_pattern(pressure,
                                      sp,
                                      constraints,
                                      false,
                                      Utilities::MPI::this_mpi_process(
                                        mpi_communicator));
      sp.compress();
    }

    template void
    make_increment_constraints(const DoFHandler<2> &,
                               const BoundaryConditions<2> &,
                               AffineConstraints<double> &);
    template void
    make_increment_constraints(const DoFHandler<3> &,
                               const BoundaryConditions<3> &,
                               AffineConstraints<double> &);
    template class FlowDoFs<2>;
    template class FlowDoFs<3>;
  } // namespace flow
} // namespace cellfront
