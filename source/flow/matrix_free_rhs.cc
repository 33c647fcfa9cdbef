#include <cellfront/flow/degree_dispatch.h>
#include <cellfront/flow/flow_dofs.h>
#include <cellfront/flow/matrix_free_rhs.h>
#include <cellfront/flow/owned_values.h>

#include <deal.II/base/mpi.h>

#include <deal.II/lac/vector.h>

#include <algorithm>

namespace cellfront
{
  namespace flow
  {
    using namespace dealii;

    namespace
    {
      /// v sized for the MatrixFree's dof index `index` (kept if it is).
      template <typename MatrixFreeType, typename Vector>
      void
      size_for(const MatrixFreeType &matrix_free,
               const unsigned int    index,
               Vector               &v)
      {
        if (v.get_partitioner().get()
            != matrix_free.get_vector_partitioner(index).get())
          matrix_free.initialize_dof_vector(v, index);
        v.zero_out_ghost_values();
      }
    } // namespace



    template <int dim>
    template <int degree>
    void
    MatrixFreeRhs<dim>::momentum_cells(const MomentumOperator<dim> &op,
                                       const double                 dt,
                                       const double                 time,
                                       const bool     explicit_convection,
                                       Function<dim> *body_force)
    {
      const auto                &matrix_free = op.get_matrix_free();
      VelocityEvaluation<degree> phi(matrix_free, 0), phi_star(matrix_free, 0);
      PressureEvaluation<degree> phi_p(matrix_free, 1);
      if (body_force)
        body_force->set_time(time);
      Vector<double> force(dim);
      Point<dim>     x;

      for (unsigned int batch = 0; batch < matrix_free.n_cell_batches();
           ++batch)
        {
          // The fields as stored (FEValues' get_function_values()): read
          // without constraints, which would zero the Dirichlet values.
          phi.reinit(batch);
          phi.read_dof_values_plain(history_term);
          phi.evaluate(EvaluationFlags::values);
          if (explicit_convection)
            {
              phi_star.reinit(batch);
              phi_star.read_dof_values_plain(extrapolated);
              phi_star.evaluate(EvaluationFlags::values
                                | EvaluationFlags::gradients);
            }
          phi_p.reinit(batch);
          phi_p.read_dof_values_plain(pressure_predictor);
          phi_p.evaluate(EvaluationFlags::values);
          const unsigned int n_lanes
            = matrix_free.n_active_entries_per_cell_batch(batch);

          for (unsigned int q = 0; q < phi.n_q_points; ++q)
            {
              const auto &rho   = op.point_density(batch, q);
              auto        value = -rho / dt * phi.get_value(q);
              if (explicit_convection)
                {
                  const auto u_star      = phi_star.get_value(q);
                  const auto grad_u_star = phi_star.get_gradient(q);
                  value -= rho
                           * (grad_u_star * u_star
                              + 0.5 * trace(grad_u_star) * u_star);
                }
              if (body_force)
                {
                  const auto points = phi.quadrature_point(q);
                  for (unsigned int lane = 0; lane < n_lanes; ++lane)
                    {
                      for (unsigned int d = 0; d < dim; ++d)
                        x[d] = points[d][lane];
                      body_force->vector_value(x, force);
                      for (unsigned int d = 0; d < dim; ++d)
                        value[d][lane] += force(d);
                    }
                }
              phi.submit_value(value, q);
              phi.submit_divergence(phi_p.get_value(q), q);
            }
          phi.integrate(EvaluationFlags::values | EvaluationFlags::gradients);
          phi.distribute_local_to_global(result);
        }
    }



    template <int dim>
    void
    MatrixFreeRhs<dim>::momentum(const MomentumOperator<dim> &op,
                                 const FlowDoFs<dim>         &dofs,
                                 const StepCoefficients      &c,
                                 const double                 dt,
                                 const double                 time,
                                 const TimeHistory           &history,
                                 const bool     explicit_convection,
                                 Function<dim> *body_force,
                                 VectorType    &rhs)
    {
      const auto    &matrix_free = op.get_matrix_free();
      const MPI_Comm comm        = dofs.mpi_communicator;
      AssertThrow(matrix_free.n_components() >= 2,
                  ExcMessage("MatrixFreeRhs: the momentum operator was set "
                             "up without the pressure space."));
      for (auto *v : {&history_term, &extrapolated, &dirichlet, &result})
        size_for(matrix_free, 0, *v);
      size_for(matrix_free, 1, pressure_predictor);

      // alpha1 u^n + alpha2 u^{n-1} (over dt in the kernel), u* (u^n on the
      // first step) and p# (p^n on the first step), as MomentumScratch
      // combines them at the points.
      copy_owned_values(history.velocity_n, result);
      copy_owned_values(history.velocity_nm1, dirichlet);
      history_term.equ(c.alpha1, result);
      history_term.add(c.alpha2, dirichlet);
      if (c.first_step)
        extrapolated = result;
      else
        {
          extrapolated.equ(c.extrapolation_n, result);
          extrapolated.add(c.extrapolation_nm1, dirichlet);
        }
      copy_owned_values(history.pressure_n, pressure_predictor);
      if (!c.first_step)
        {
          size_for(matrix_free, 1, increment_result);
          copy_owned_values(history.increment_n, increment_result);
          pressure_predictor.add(c.predictor_n, increment_result);
          copy_owned_values(history.increment_nm1, increment_result);
          pressure_predictor.add(c.predictor_nm1, increment_result);
        }
      history_term.update_ghost_values();
      extrapolated.update_ghost_values();
      pressure_predictor.update_ghost_values();

      result = 0.;
      dispatch_degree<2, 4>(
        dofs.fe_velocity.degree,
        [&](auto degree) {
          momentum_cells<decltype(degree)::value>(op,
                                                  dt,
                                                  time,
                                                  explicit_convection,
                                                  body_force);
        },
        "MatrixFreeRhs");
      result.compress(VectorOperation::add);

      // The Dirichlet values' part: -A u_D with u_D the constraints'
      // inhomogeneities, as distribute_local_to_global() with the cell
      // matrix subtracts it.
      dirichlet          = 0.;
      bool inhomogeneous = false;
      for (const auto &line : dofs.velocity_constraints.get_lines())
        if (line.inhomogeneity != 0.
            && dofs.velocity_owned.is_element(line.index))
          {
            dirichlet(line.index) = line.inhomogeneity;
            inhomogeneous         = true;
          }
      if (Utilities::MPI::logical_or(inhomogeneous, comm))
        {
          dirichlet.update_ghost_values();
          op.subtract_plain(dirichlet, result);
        }

      AssertDimension(rhs.locally_owned_size(), result.locally_owned_size());
      AssertThrow(!rhs.has_ghost_elements(),
                  ExcMessage("MatrixFreeRhs::momentum(): rhs must hold the "
                             "locally owned dofs only."));
      std::copy(result.begin(), result.end(), rhs.begin());
    }



    template <int dim>
    template <int degree>
    void
    MatrixFreeRhs<dim>::divergence_cells(const MomentumOperator<dim> &op,
                                         const double                 factor,
                                         const bool rotational)
    {
      const auto                &matrix_free = op.get_matrix_free();
      VelocityEvaluation<degree> phi(matrix_free, 0);
      PressureEvaluation<degree> phi_increment(matrix_free, 1),
        phi_rotational(matrix_free, 2);
      for (unsigned int batch = 0; batch < matrix_free.n_cell_batches();
           ++batch)
        {
          phi.reinit(batch);
          phi.read_dof_values_plain(velocity);
          phi.evaluate(EvaluationFlags::gradients);
          phi_increment.reinit(batch);
          if (rotational)
            phi_rotational.reinit(batch);
          for (unsigned int q = 0; q < phi.n_q_points; ++q)
            {
              const auto div_u = phi.get_divergence(q);
              phi_increment.submit_value(factor * div_u, q);
              if (rotational)
                phi_rotational.submit_value(op.point_viscosity(batch, q)
                                              * div_u,
                                            q);
            }
          phi_increment.integrate(EvaluationFlags::values);
          phi_increment.distribute_local_to_global(increment_result);
          if (rotational)
            {
              phi_rotational.integrate(EvaluationFlags::values);
              phi_rotational.distribute_local_to_global(rotational_result);
            }
        }
    }



    template <int dim>
    void
    MatrixFreeRhs<dim>::divergence(const MomentumOperator<dim> &op,
                                   const FlowDoFs<dim>         &dofs,
                                   const VectorType            &u,
                                   const double                 factor,
                                   VectorType                  &increment_rhs,
                                   VectorType                  *rotational_rhs)
    {
      const auto &matrix_free = op.get_matrix_free();
      AssertThrow(matrix_free.n_components() >= 3,
                  ExcMessage("MatrixFreeRhs: the momentum operator was set "
                             "up without the pressure spaces."));
      size_for(matrix_free, 0, velocity);
      size_for(matrix_free, 1, increment_result);
      size_for(matrix_free, 2, rotational_result);
      copy_owned_values(u, velocity);
      velocity.update_ghost_values();
      increment_result      = 0.;
      rotational_result     = 0.;
      const bool rotational = rotational_rhs != nullptr;
      dispatch_degree<2, 4>(
        dofs.fe_velocity.degree,
        [&](auto degree) {
          divergence_cells<decltype(degree)::value>(op, factor, rotational);
        },
        "MatrixFreeRhs");
      increment_result.compress(VectorOperation::add);
      AssertDimension(increment_rhs.locally_owned_size(),
                      increment_result.locally_owned_size());
      std::copy(increment_result.begin(),
                increment_result.end(),
                increment_rhs.begin());
      if (rotational)
        {
          rotational_result.compress(VectorOperation::add);
          std::copy(rotational_result.begin(),
                    rotational_result.end(),
                    rotational_rhs->begin());
        }
    }

    template class MatrixFreeRhs<2>;
    template class MatrixFreeRhs<3>;
  } // namespace flow
} // namespace cellfront
