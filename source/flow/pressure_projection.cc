#include <cellfront/flow/boundary_conditions.h>
#include <cellfront/flow/flow_parameters.h>
#include <cellfront/flow/material_model.h>
#include <cellfront/flow/pressure_projection.h>

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/vector.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/numerics/vector_tools.h>

namespace cellfront
{
  namespace flow
  {
    using namespace dealii;

    namespace
    {
      // The Chebyshev degree of the pressure multigrid's smoother. Degree 1
      // took the least wall of 1, 2 and 4 in the 3D and the 2D scene
      // (doc/benchmarks/momentum_multigrid.md, "The pressure without a
      // matrix"): more iterations, but each much cheaper.
      constexpr unsigned int pressure_smoother_degree = 1;
    } // namespace

    template <int dim>
    PressureProjection<dim>::PressureProjection(
      const FlowDoFs<dim>      &dofs,
      const FlowParameters     &parameters,
      const MaterialModel<dim> &material,
      TimerOutput              &timer)
      : dofs(dofs)
      , parameters(parameters)
      , material(material)
      , timer(timer)
    {}



    template <int dim>
    void
    PressureProjection<dim>::reinit()
    {
      const bool rotational = parameters.rotational;
      // The last mesh's levels go first (they hold copies of its meshes).
      multigrid.reset();
      if (parameters.pressure_preconditioner == "matrix-free multigrid")
        {
          multigrid = PressureMultigrid<dim>::create(dofs,
                                                     rotational,
                                                     pressure_smoother_degree);
          return;
        }
      {
        TrilinosWrappers::SparsityPattern sp;
        dofs.make_pressure_sparsity(dofs.increment_constraints, sp);
        laplace_matrix.reinit(sp);
      }
      if (rotational)
        {
          TrilinosWrappers::SparsityPattern sp;
          dofs.make_pressure_sparsity(dofs.pressure_constraints, sp);
          mass_matrix.reinit(sp);
        }

      const QGauss<dim>  quadrature(dofs.fe_pressure.degree + 1);
      FEValues<dim>      fe_values(dofs.fe_pressure,
                              quadrature,
                              update_values | update_gradients
                                | update_JxW_values);
      const unsigned int n = dofs.fe_pressure.n_dofs_per_cell();
      FullMatrix<double> laplace(n, n), mass(n, n);
      std::vector<types::global_dof_index> indices(n);

      for (const auto &cell : dofs.pressure.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            laplace = 0;
            mass    = 0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  {
                    laplace(i, j) += fe_values.shape_grad(i, q)
                                     * fe_values.shape_grad(j, q)
                                     * fe_values.JxW(q);
                    mass(i, j) += fe_values.shape_value(i, q)
                                  * fe_values.shape_value(j, q)
                                  * fe_values.JxW(q);
                  }
            cell->get_dof_indices(indices);
            dofs.increment_constraints
              .distribute_local_to_global(laplace, indices, laplace_matrix);
            if (rotational)
              dofs.pressure_constraints.distribute_local_to_global(mass,
                                                                   indices,
                                                                   mass_matrix);
          }
      laplace_matrix.compress(VectorOperation::add);

      const auto amg = pressure_amg_data(dofs.fe_pressure.degree);
      laplace_preconditioner.initialize(laplace_matrix, amg);

      if (rotational)
        {
          mass_matrix.compress(VectorOperation::add);
          mass_preconditioner.initialize(mass_matrix, amg);
        }
    }



    template <int dim>
    void
    PressureProjection<dim>::project(const VectorType      &velocity,
                                     const double           factor,
                                     const double           time,
                                     const VectorType      &pressure_n,
                                     VectorType            &phi,
                                     VectorType            &p_new,
                                     const DivergenceTerms &divergence_terms)
    {
      VectorType increment_rhs, rotational_rhs;
      assemble_divergence_terms(velocity,
                                factor,
                                time,
                                divergence_terms,
                                increment_rhs,
                                parameters.rotational ? &rotational_rhs :
                                                        nullptr);
      {
        TimerOutput::Scope scope(timer, "solve pressure");
        last_iterations = multigrid ? multigrid->solve_laplace(
                            increment_rhs,
                            phi,
                            absolute_tolerance(increment_rhs),
                            parameters.linear_solver_max_iterations) :
                                      solve_cg(laplace_matrix,
                                               laplace_preconditioner,
                                               increment_rhs,
                                               phi);
        dofs.increment_constraints.distribute(phi);
        if (dofs.boundary_conditions.pressure_has_null_space())
          {
            VectorType ghosted(dofs.pressure_owned,
                               dofs.pressure_relevant,
                               dofs.mpi_communicator);
            ghosted = phi;
            remove_mean(phi, ghosted);
          }
      }

      p_new.reinit(dofs.pressure_owned, dofs.mpi_communicator);
      p_new = pressure_n;
      p_new.add(1., phi);
      if (parameters.rotational)
        {
          // p -= Pi(mu div u^{n+1}), the L2 projection onto the pressure space.
          TimerOutput::Scope scope(timer, "rotational correction");
          VectorType         correction;
          if (multigrid)
            multigrid->solve_mass(rotational_rhs,
                                  correction,
                                  absolute_tolerance(rotational_rhs),
                                  parameters.linear_solver_max_iterations);
          else
            solve_cg(mass_matrix,
                     mass_preconditioner,
                     rotational_rhs,
                     correction);
          dofs.pressure_constraints.distribute(correction);
          p_new.add(-1., correction);
        }
    }



    template <int dim>
    void
    PressureProjection<dim>::remove_mean(VectorType       &v_owned,
                                         const VectorType &v_ghosted) const
    {
      const double mean
        = VectorTools::compute_mean_value(dofs.pressure,
                                          QGauss<dim>(dofs.fe_pressure.degree
                                                      + 1),
                                          v_ghosted,
                                          0);
      v_owned.add(-mean);
    }



    template <int dim>
    void
    PressureProjection<dim>::assemble_divergence_terms(
      const VectorType      &velocity,
      const double           factor,
      const double           time,
      const DivergenceTerms &divergence_terms,
      VectorType            &increment_rhs,
      VectorType            *rotational_rhs)
    {
      TimerOutput::Scope scope(timer, "assemble pressure");
      increment_rhs.reinit(dofs.pressure_owned, dofs.mpi_communicator);
      if (rotational_rhs)
        rotational_rhs->reinit(dofs.pressure_owned, dofs.mpi_communicator);
      if (divergence_terms)
        divergence_terms(velocity, factor, increment_rhs, rotational_rhs);
      else
        assemble_divergence_cells(velocity,
                                  factor,
                                  time,
                                  increment_rhs,
                                  rotational_rhs);
      increment_rhs.compress(VectorOperation::add);
      if (rotational_rhs)
        rotational_rhs->compress(VectorOperation::add);

      // Without an open side the Neumann problem is singular: make the
      // right-hand side orthogonal to the constants on the free dofs.
      if (dofs.boundary_conditions.pressure_has_null_space())
        {
          double       sum   = 0.;
          unsigned int count = 0;
          for (const auto i : dofs.pressure_owned)
            if (!dofs.increment_constraints.is_constrained(i))
              {
                sum += increment_rhs(i);
                ++count;
              }
          sum   = Utilities::MPI::sum(sum, dofs.mpi_communicator);
          count = Utilities::MPI::sum(count, dofs.mpi_communicator);
          for (const auto i : dofs.pressure_owned)
            if (!dofs.increment_constraints.is_constrained(i))
              increment_rhs(i) -= sum / count;
          increment_rhs.compress(VectorOperation::insert);
        }
    }



    template <int dim>
    void
    PressureProjection<dim>::assemble_divergence_cells(
      const VectorType &velocity,
      const double      factor,
      const double      time,
      VectorType       &increment_rhs,
      VectorType       *rotational_rhs) const
    {
      const QGauss<dim> quadrature(dofs.fe_velocity.degree + 1);
      FEValues<dim>     fe_values(dofs.fe_velocity,
                              quadrature,
                              update_gradients | update_quadrature_points
                                | update_JxW_values);
      FEValues<dim> fe_values_p(dofs.fe_pressure, quadrature, update_values);
      const FEValuesExtractors::Vector velocities(0);
      const unsigned int               n = dofs.fe_pressure.n_dofs_per_cell();
      Vector<double>                   cell_increment(n), cell_rotational(n);
      std::vector<types::global_dof_index> indices(n);
      std::vector<double>                  div_u(quadrature.size()), rho, mu;

      for (const auto &cell : dofs.velocity.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            const auto pcell = dofs.pressure_cell(cell);
            fe_values_p.reinit(pcell);
            fe_values[velocities].get_function_divergences(velocity, div_u);
            if (rotational_rhs)
              material.value_list(cell,
                                  fe_values.get_quadrature_points(),
                                  time,
                                  rho,
                                  mu);
            cell_increment  = 0;
            cell_rotational = 0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              for (unsigned int i = 0; i < n; ++i)
                {
                  const double v = div_u[q] * fe_values_p.shape_value(i, q)
                                   * fe_values.JxW(q);
                  cell_increment(i) += factor * v;
                  if (rotational_rhs)
                    cell_rotational(i) += mu[q] * v;
                }
            pcell->get_dof_indices(indices);
            dofs.increment_constraints.distribute_local_to_global(
              cell_increment,
              indices,
              increment_rhs);
            if (rotational_rhs)
              dofs.pressure_constraints.distribute_local_to_global(
                cell_rotational,
                indices,
                *rotational_rhs);
          }
    }



    template <int dim>
    double
    PressureProjection<dim>::absolute_tolerance(const VectorType &rhs) const
    {
      return parameters.linear_solver_tolerance * rhs.l2_norm() + 1e-300;
    }



    template <int dim>
    unsigned int
    PressureProjection<dim>::solve_cg(
      const TrilinosWrappers::SparseMatrix    &matrix,
      const TrilinosWrappers::PreconditionAMG &preconditioner,
      const VectorType                        &rhs,
      VectorType                              &solution) const
    {
      solution.reinit(rhs);
      SolverControl        control(parameters.linear_solver_max_iterations,
                            absolute_tolerance(rhs));
      SolverCG<VectorType> solver(control);
      solver.solve(matrix, solution, rhs, preconditioner);
      return control.last_step();
    }

    template class PressureProjection<2>;
    template class PressureProjection<3>;
  } // namespace flow
} // namespace cellfront
