#pragma once

#include <cellfront/flow/momentum_operator.h>
#include <cellfront/flow/time_history.h>

#include <deal.II/base/function.h>

#include <deal.II/lac/trilinos_vector.h>

namespace cellfront
{
  namespace flow
  {
    template <int dim>
    class FlowDoFs;

    /**
     * The right-hand sides of a projection step without a matrix or
     * FEValues: cell batch by cell batch on the momentum operator's
     * MatrixFree, with rho and mu at the quadrature points as the operator's
     * last set_coefficients() left them, so that the material (the cells'
     * indicator) is evaluated once per step for the operator and both
     * right-hand sides. The operator must have been set up with the
     * pressure as its dof index 1 (with the increment's constraints) and 2
     * (with the pressure's own): MomentumMultigrid does so.
     *
     * - momentum(): what MomentumAssembler puts on the right-hand side with
     *   explicit or no convection: -rho (alpha1 u^n + alpha2 u^{n-1}) / dt
     *   - rho (grad u* u* + 1/2 div u* u*) + f against v, p# against div v,
     *   less the Dirichlet values' part A u_D.
     * - divergence(): PressureProjection's factor (div u, q) and, for the
     *   rotational form, (mu div u, q).
     *
     * For velocity degrees 2 to 4 (the flow solver's range), on the same
     * Gauss points (k + 1 per direction) as the assembled terms:
     * the two agree to round-off (tests/matrix_free_rhs.cc) for fields that
     * satisfy their constraints, as the solver's do. (MatrixFree reads a
     * periodic dof's value from the dof it is identified with.)
     */
    template <int dim>
    class MatrixFreeRhs
    {
    public:
      using VectorType   = TimeHistory::VectorType;
      using MFVectorType = typename MomentumOperator<dim>::VectorType;

      /// The momentum right-hand side of the step from `history` to `time`
      /// with coefficients c, into `rhs` (locally owned; the fronts' forces
      /// are the caller's), with the Dirichlet values of `dofs`' velocity
      /// constraints and the body force `body_force` (none if nullptr).
      void
      momentum(const MomentumOperator<dim> &op,
               const FlowDoFs<dim>         &dofs,
               const StepCoefficients      &c,
               const double                 dt,
               const double                 time,
               const TimeHistory           &history,
               const bool                   explicit_convection,
               dealii::Function<dim>       *body_force,
               VectorType                  &rhs);

      /// factor (div u, q) into `increment_rhs` and, if not nullptr,
      /// (mu div u, q) into `rotational_rhs` (both locally owned, not yet
      /// compressed: the caller adds them up).
      void
      divergence(const MomentumOperator<dim> &op,
                 const FlowDoFs<dim>         &dofs,
                 const VectorType            &velocity,
                 const double                 factor,
                 VectorType                  &increment_rhs,
                 VectorType                  *rotational_rhs);

    private:
      /// The velocity of degree `degree` and the pressure of one less, on
      /// the velocity's Gauss points.
      template <int degree>
      using VelocityEvaluation =
        typename MomentumOperator<dim>::template CellEvaluation<degree>;
      template <int degree>
      using PressureEvaluation = dealii::FEEvaluation<dim,
                                                      degree - 1,
                                                      degree + 1,
                                                      1,
                                                      double,
                                                      core::VectorizedDouble>;

      template <int degree>
      void
      momentum_cells(const MomentumOperator<dim> &op,
                     const double                 dt,
                     const double                 time,
                     const bool                   explicit_convection,
                     dealii::Function<dim>       *body_force);

      template <int degree>
      void
      divergence_cells(const MomentumOperator<dim> &op,
                       const double                 factor,
                       const bool                   rotational);

      /// The fields the kernels read (with ghosts) and write.
      MFVectorType history_term, extrapolated, pressure_predictor, dirichlet,
        result;
      MFVectorType velocity, increment_result, rotational_result;
    };
  } // namespace flow
} // namespace cellfront
