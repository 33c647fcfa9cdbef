#include <cellfront/flow/boundary_conditions.h>
#include <cellfront/flow/flow_parameters.h>
#include <cellfront/flow/material_model.h>
#include <cellfront/flow/navier_stokes_projection.h>
#include <cellfront/flow/owned_values.h>

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/numerics/error_estimator.h>
#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <string>

namespace cellfront
{
  namespace flow
  {
    using namespace dealii;

    template <int dim>
    NavierStokesProjection<dim>::NavierStokesProjection(
      parallel::distributed::Triangulation<dim> &triangulation,
      const FlowParameters                      &parameters,
      const BoundaryConditions<dim>             &boundary_conditions,
      const MaterialModel<dim>                  &material,
      Function<dim>                             *body_force,
      TimerOutput                               &timer)
      : parameters(parameters)
      , material(material)
      , body_force(body_force)
      , timer(timer)
      , dofs(triangulation, boundary_conditions, parameters.velocity_degree)
      , momentum_matrix(dofs)
      , momentum_assembler(dofs, parameters, material, body_force, timer)
      , momentum_solver(dofs, parameters, timer)
      , pressure_projection(dofs, parameters, material, timer)
    {
      mesh_change_connection
        = triangulation.signals.any_change.connect([this]() {
            ++mesh_version;
          });
    }



    template <int dim>
    NavierStokesProjection<dim>::~NavierStokesProjection() = default;



    template <int dim>
    void
    NavierStokesProjection<dim>::setup_dofs()
    {
      TimerOutput::Scope scope(timer, "setup");
      ++mesh_version;

      dofs.distribute(history.time);
      // The matrix-free path keeps no momentum matrix, but its operator is
      // as invalid on the new dofs.
      if (!parameters.matrix_free_momentum(dim))
        momentum_matrix.reinit(
          material.constant_background() && parameters.momentum_corrections
          && parameters.convection
               != FlowParameters::Convection::semi_implicit);
      momentum_matrix.valid = false;
      momentum_rhs.reinit(dofs.velocity_owned, dofs.mpi_communicator);
      history.reinit(dofs.velocity_owned,
                     dofs.velocity_relevant,
                     dofs.pressure_owned,
                     dofs.pressure_relevant,
                     dofs.mpi_communicator);
      momentum_solver.reinit(material.viscosity_contrast());
      pressure_projection.reinit();
    }



    template <int dim>
    void
    NavierStokesProjection<dim>::set_initial_conditions(Function<dim> &velocity,
                                                        Function<dim> &pressure,
                                                        const double   time)
    {
      velocity.set_time(time);
      pressure.set_time(time);
      dofs.make_velocity_constraints(time);

      VectorType u(dofs.velocity_owned, dofs.mpi_communicator);
      VectorTools::interpolate(dofs.velocity, velocity, u);
      dofs.velocity_constraints.distribute(u);

      VectorType p(dofs.pressure_owned, dofs.mpi_communicator);
      VectorTools::interpolate(dofs.pressure, pressure, p);
      dofs.pressure_constraints.distribute(p);
      history.start(u, p, time);
    }



    template <int dim>
    typename NavierStokesProjection<dim>::State
    NavierStokesProjection<dim>::save_state() const
    {
      State state;
      state.history      = history;
      state.mesh_version = mesh_version;
      state.n_dofs       = n_dofs();
      return state;
    }



    template <int dim>
    void
    NavierStokesProjection<dim>::restore_state(const State &state)
    {
      AssertThrow(
        state.mesh_version == mesh_version && state.n_dofs == n_dofs()
          && state.history.velocity_n.size() == dofs.velocity.n_dofs()
          && state.history.pressure_n.size() == dofs.pressure.n_dofs(),
        ExcMessage("NavierStokesProjection::restore_state(): the state was "
                   "saved at t = "
                   + std::to_string(state.history.time) + " (step "
                   + std::to_string(state.history.step_number) + ", "
                   + std::to_string(state.n_dofs)
                   + " dofs) on a mesh that has changed since (now "
                   + std::to_string(n_dofs())
                   + " dofs). A state can only be restored on the mesh and "
                     "dofs it was saved on."));
      history = state.history;
      // Rebuild the momentum operator and its AMG at the next step, as on a
      // fresh start: the retried step then does not depend on the discarded
      // ones (their matrices, or when the AMG was last built).
      momentum_matrix.valid = false;
    }



    template <int dim>
    void
    NavierStokesProjection<dim>::advance(const double       dt,
                                         const FrontForces &front_forces)
    {
      AssertThrow(dt > 0 && std::isfinite(dt),
                  ExcMessage("NavierStokesProjection::advance(): the time "
                             "step must be positive and finite, not "
                             + std::to_string(dt) + "."));
      const StepCoefficients c          = history.coefficients(dt);
      const bool             first_step = c.first_step;
      const double           alpha0     = c.alpha0;
      const double           new_time   = history.time + dt;

      {
        TimerOutput::Scope scope(timer, "constraints");
        dofs.make_velocity_constraints(new_time);
      }

      // A new operator (matrix or matrix-free coefficients) when the mesh,
      // rho, mu, dt or an implicit convection field change.
      const bool matrix_free = parameters.matrix_free_momentum(dim);
      const bool new_operator
        = !momentum_matrix.valid || !material.constant()
          || parameters.convection == FlowParameters::Convection::semi_implicit
          || std::abs(momentum_matrix.mass_coefficient - alpha0 / dt)
               > 1e-12 * alpha0 / dt;
      const double mass_coefficient = alpha0 / dt;
      // The matrix-free path sets its operator's coefficients first and
      // evaluates both right-hand sides with them (MatrixFreeRhs): the
      // material is evaluated once per step.
      if (new_operator && matrix_free)
        momentum_solver.set_operator(material,
                                     new_time,
                                     mass_coefficient,
                                     !momentum_matrix.valid);
      bool symmetric;
      if (matrix_free)
        {
          {
            TimerOutput::Scope scope(timer, "assemble momentum");
            matrix_free_rhs.momentum(
              momentum_solver.matrix_free_operator(),
              dofs,
              c,
              dt,
              new_time,
              history,
              parameters.convection
                == FlowParameters::Convection::explicit_extrapolated,
              body_force,
              momentum_rhs);
          }
          ForceTerm<dim>::add_front_forces(front_forces,
                                           dofs.velocity_constraints,
                                           momentum_rhs,
                                           timer);
          momentum_rhs.compress(VectorOperation::add);
          symmetric = momentum_solver.matrix_free_operator().symmetric();
        }
      else
        {
          momentum_assembler.assemble(new_operator,
                                      c,
                                      dt,
                                      new_time,
                                      history,
                                      front_forces,
                                      momentum_matrix,
                                      momentum_rhs);
          symmetric = momentum_assembler.symmetric();
        }
      if (new_operator)
        {
          if (!matrix_free)
            momentum_solver.matrix_assembled(momentum_matrix.matrix,
                                             !momentum_matrix.valid,
                                             mass_coefficient);
          momentum_matrix.valid            = true;
          momentum_matrix.mass_coefficient = mass_coefficient;
          ++n_momentum_assemblies;
        }

      // Owned copies of the ghosted history (copy_owned_values(): an
      // assignment would build an Epetra_Import every step).
      VectorType u_n(momentum_rhs);
      copy_owned_values(history.velocity_n, u_n);
      VectorType u_new(u_n);
      if (!first_step)
        {
          VectorType u_old(momentum_rhs);
          copy_owned_values(history.velocity_nm1, u_old);
          u_new.sadd(c.extrapolation_n, c.extrapolation_nm1, u_old);
        }
      if (matrix_free)
        momentum_solver.solve(momentum_rhs, symmetric, u_new);
      else
        momentum_solver.solve(momentum_matrix.matrix,
                              momentum_rhs,
                              symmetric,
                              u_new);
      AssertThrow(std::isfinite(u_new.l2_norm()),
                  ExcMessage("The velocity became non-finite at step "
                             + std::to_string(history.step_number + 1)
                             + " (time " + std::to_string(new_time)
                             + ", solver units)."));

      // The history's layout (its map shared) and a kept import.
      VectorType u_new_ghosted(history.velocity_n);
      velocity_import.copy(u_new, u_new_ghosted);

      VectorType phi, p_new;
      if (matrix_free)
        {
          const MomentumOperator<dim> &op
            = momentum_solver.matrix_free_operator();
          pressure_projection.project(
            u_new_ghosted,
            -alpha0 * op.minimal_density() / dt,
            new_time,
            history.pressure_n,
            phi,
            p_new,
            [&](const VectorType &u,
                const double      factor,
                VectorType       &increment_rhs,
                VectorType       *rotational_rhs) {
              matrix_free_rhs
                .divergence(op, dofs, u, factor, increment_rhs, rotational_rhs);
            });
        }
      else
        pressure_projection.project(u_new_ghosted,
                                    -alpha0
                                      * momentum_assembler.minimal_density()
                                      / dt,
                                    new_time,
                                    history.pressure_n,
                                    phi,
                                    p_new);

      // Diagnostics of the step, then rotate the history.
      {
        VectorType change(u_new);
        change -= u_n;
        const double norm    = u_new.l2_norm();
        last_relative_change = norm > 0 ? change.l2_norm() / (dt * norm) : 0.;
        last_cfl             = u_new.linfty_norm() * dt / dofs.h_min;
      }
      history.push(u_new_ghosted, phi, p_new, dt, c);
    }



    template <int dim>
    void
    NavierStokesProjection<dim>::estimate_error(Vector<float> &indicators) const
    {
      indicators.reinit(dofs.triangulation.n_active_cells());
      KellyErrorEstimator<dim>::estimate(
        dofs.velocity,
        QGauss<dim - 1>(dofs.fe_velocity.degree + 1),
        {},
        history.velocity_n,
        indicators,
        ComponentMask(),
        nullptr,
        numbers::invalid_unsigned_int,
        dofs.triangulation.locally_owned_subdomain());
    }



    template <int dim>
    void
    NavierStokesProjection<dim>::prepare_for_mesh_change()
    {
      history_transfer.prepare_for_mesh_change(dofs, history);
    }



    template <int dim>
    void
    NavierStokesProjection<dim>::finish_mesh_change()
    {
      setup_dofs();
      history_transfer.interpolate(dofs, history);
    }



    template <int dim>
    void
    NavierStokesProjection<dim>::prepare_for_serialization()
    {
      history_transfer.prepare_for_serialization(dofs, history);
    }



    template <int dim>
    void
    NavierStokesProjection<dim>::deserialize()
    {
      // The constraints take the Dirichlet values at the restored time.
      setup_dofs();
      history_transfer.deserialize(dofs, history);
      momentum_matrix.valid = false;
    }



    template <int dim>
    void
    NavierStokesProjection<dim>::match_pressure_mean(Function<dim> &reference)
    {
      // Mean of the reference by quadrature on the current mesh.
      const QGauss<dim>   quadrature(dofs.fe_pressure.degree + 2);
      FEValues<dim>       fe_values(dofs.fe_pressure,
                              quadrature,
                              update_values | update_quadrature_points
                                | update_JxW_values);
      std::vector<double> p_h(quadrature.size());
      double              integral[3] = {0., 0., 0.};
      for (const auto &cell : dofs.pressure.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            fe_values.get_function_values(history.pressure_n, p_h);
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              {
                integral[0] += reference.value(fe_values.quadrature_point(q))
                               * fe_values.JxW(q);
                integral[1] += p_h[q] * fe_values.JxW(q);
                integral[2] += fe_values.JxW(q);
              }
          }
      Utilities::MPI::sum(ArrayView<const double>(integral, 3),
                          dofs.mpi_communicator,
                          ArrayView<double>(integral, 3));
      VectorType p(dofs.pressure_owned, dofs.mpi_communicator);
      p = history.pressure_n;
      p.add((integral[0] - integral[1]) / integral[2]);
      history.pressure_n = p;
    }

    template <int dim>
    double
    NavierStokesProjection<dim>::largest_boundary_velocity() const
    {
      // The inhomogeneities are the Dirichlet values (hanging nodes and
      // periodicity add none).
      double largest = 0.;
      for (const auto &line : dofs.velocity_constraints.get_lines())
        if (dofs.velocity_owned.is_element(line.index))
          largest = std::max(largest, std::abs(line.inhomogeneity));
      return Utilities::MPI::max(largest, dofs.mpi_communicator);
    }



    template class NavierStokesProjection<2>;
    template class NavierStokesProjection<3>;
  } // namespace flow
} // namespace cellfront
