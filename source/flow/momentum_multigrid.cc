#include <cellfront/flow/boundary_conditions.h>
#include <cellfront/flow/flow_dofs.h>
#include <cellfront/flow/material_model.h>
#include <cellfront/flow/momentum_amg.h>
#include <cellfront/flow/momentum_multigrid.h>

#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>

#include <memory>

namespace cellfront
{
  namespace flow
  {
    using namespace dealii;

    namespace
    {
      // The same constrained dofs and weights, without the Dirichlet
      // values: the levels' operators and the transfer act on corrections.
      AffineConstraints<double>
      homogeneous(const AffineConstraints<double> &constraints,
                  const IndexSet                  &relevant)
      {
        AffineConstraints<double> result(relevant);
        for (const auto &line : constraints.get_lines())
          {
            result.add_line(line.index);
            result.add_entries(line.index, line.entries);
          }
        result.close();
        return result;
      }

      // Smoothing range of the Chebyshev smoother: step-75's (the
      // eigenvalues in [lambda_max / 20, 1.2 lambda_max] are damped).
      constexpr double       smoothing_range     = 20.;
      constexpr unsigned int eigenvalue_estimate = 20;
    } // namespace



    template <int dim>
    void
    MomentumMultigrid<dim>::reinit(
      const FlowDoFs<dim>                   &dofs,
      const std::vector<types::boundary_id> &do_nothing_sides,
      const unsigned int                     n_coarse_rows,
      const unsigned int                     chebyshev_degree,
      const bool                             smoothed)
    {
      coarse_size          = n_coarse_rows;
      smoother_degree      = chebyshev_degree;
      smoothed_aggregation = smoothed;
      fine_constraints
        = homogeneous(dofs.velocity_constraints, dofs.velocity_relevant);
      // The pressure beside the velocity: MatrixFreeRhs evaluates the
      // step's right-hand sides on the fine operator's cells and
      // coefficients.
      fine.reinit(mapping,
                  dofs.velocity,
                  fine_constraints,
                  do_nothing_sides,
                  {{&dofs.pressure, &dofs.increment_constraints},
                   {&dofs.pressure, &dofs.pressure_constraints}});
      // The smoother's operator differs from the fine one only in its
      // coefficients (those of the last rebuild).
      smoothing_operator.reinit(fine);

      if (!coarse_fe)
        coarse_fe = std::make_unique<FESystem<dim>>(FE_Q<dim>(1), dim);
      coarse_dofs.reinit(dofs.triangulation);
      coarse_dofs.distribute_dofs(*coarse_fe);
      IndexSet coarse_relevant;
      DoFTools::extract_locally_relevant_dofs(coarse_dofs, coarse_relevant);
      {
        AffineConstraints<double> constraints(coarse_relevant);
        DoFTools::make_hanging_node_constraints(coarse_dofs, constraints);
        dofs.boundary_conditions.make_velocity_constraints(coarse_dofs,
                                                           0.,
                                                           constraints);
        constraints.close();
        coarse_constraints = homogeneous(constraints, coarse_relevant);
      }
      coarse.reinit(mapping, coarse_dofs, coarse_constraints, do_nothing_sides);

      transfer.reinit_polynomial_transfer(dofs.velocity,
                                          coarse_dofs,
                                          fine_constraints,
                                          coarse_constraints);

      const IndexSet coarse_owned = coarse_dofs.locally_owned_dofs();
      TrilinosWrappers::SparsityPattern sp(coarse_owned,
                                           coarse_owned,
                                           coarse_relevant,
                                           dofs.mpi_communicator);
      DoFTools::make_sparsity_pattern(coarse_dofs,
                                      sp,
                                      coarse_constraints,
                                      false,
                                      Utilities::MPI::this_mpi_process(
                                        dofs.mpi_communicator));
      sp.compress();
      coarse_amg.clear();
      smoother.clear();
      material = nullptr;
      coarse_matrix.reinit(sp);
      null_space = RigidMotions<dim>::on_owned_dofs(coarse_dofs, coarse_owned);

      fine.initialize_dof_vector(residual);
      coarse.initialize_dof_vector(coarse_residual);
      coarse.initialize_dof_vector(coarse_correction);
    }



    template <int dim>
    void
    MomentumMultigrid<dim>::set_operator(const MaterialModel<dim> &material,
                                         const double              time,
                                         const double mass_coefficient)
    {
      this->material         = &material;
      this->time             = time;
      this->mass_coefficient = mass_coefficient;
      fine.set_coefficients(material, time, mass_coefficient);
    }



    template <int dim>
    void
    MomentumMultigrid<dim>::rebuild_preconditioner()
    {
      AssertThrow(material != nullptr,
                  ExcMessage("MomentumMultigrid::rebuild_preconditioner() "
                             "before set_operator()."));
      // The cycle's operator, its diagonal (computed anew on the cells whose
      // coefficients changed since the last rebuild) and, at the next
      // smoothing, its eigenvalue bounds: all of one operator, however old.
      // The fine operator's, set for this material, time and coefficient.
      smoothing_operator.copy_coefficients(fine);
      auto inverse_diagonal = std::make_shared<DiagonalMatrix<VectorType>>();
      smoothing_operator.compute_diagonal(fine_constraints,
                                          inverse_diagonal->get_vector());
      for (auto &d : inverse_diagonal->get_vector())
        d = 1. / d;
      typename Smoother::AdditionalData data;
      data.degree              = smoother_degree;
      data.smoothing_range     = smoothing_range;
      data.eig_cg_n_iterations = eigenvalue_estimate;
      data.preconditioner      = inverse_diagonal;
      smoother.initialize(smoothing_operator, data);

      coarse.set_coefficients(*material, time, mass_coefficient);
      coarse.compute_matrix(coarse_constraints, coarse_matrix);
      coarse_amg.clear();
      initialize_momentum_amg<dim>(coarse_amg,
                                   coarse_matrix.trilinos_matrix(),
                                   null_space,
                                   coarse_size,
                                   false,
                                   smoothed_aggregation);
    }



    template <int dim>
    void
    MomentumMultigrid<dim>::vmult(VectorType &dst, const VectorType &src) const
    {
      // Pre-smoothing from zero, the coarse correction of its residual,
      // post-smoothing.
      smoother.vmult(dst, src);
      smoothing_operator.vmult(residual, dst);
      residual.sadd(-1., 1., src);
      coarse_residual = 0.;
      transfer.restrict_and_add(coarse_residual, residual);
      coarse_amg.vmult(coarse_correction, coarse_residual);
      transfer.prolongate_and_add(dst, coarse_correction);
      smoother.step(dst, src);
      // The constrained rows are the identity's (as the operator's).
      for (const unsigned int i : fine.get_matrix_free().get_constrained_dofs())
        dst.local_element(i) = src.local_element(i);
    }

    template class MomentumMultigrid<2>;
    template class MomentumMultigrid<3>;
  } // namespace flow
} // namespace cellfront
