#pragma once

#include <cellfront/flow/flow_dofs.h>
#include <cellfront/flow/pressure_multigrid.h>
#include <cellfront/flow/time_history.h>

#include <deal.II/base/timer.h>

#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <functional>
#include <memory>

namespace cellfront
{
  namespace flow
  {
    class FlowParameters;
    template <int dim>
    class MaterialModel;

    /**
     * The projection step: the pressure Poisson equation with the constant
     * coefficient chi = min rho for the increment,
     *   (grad phi, grad q) = -(alpha0 chi / dt) (div u~^{n+1}, q),
     * and the update p^{n+1} = p^n + phi (rotational form: minus the L2
     * projection of mu div u~^{n+1}). Its Laplace and mass matrices and their
     * AMGs are built once per mesh ('flow solver/pressure preconditioner =
     * AMG'), or neither is assembled and both are applied cell by cell
     * (PressureMultigrid).
     */
    template <int dim>
    class PressureProjection
    {
    public:
      using VectorType = TimeHistory::VectorType;

      PressureProjection(const FlowDoFs<dim>      &dofs,
                         const FlowParameters     &parameters,
                         const MaterialModel<dim> &material,
                         dealii::TimerOutput      &timer);

      /// The matrices and their preconditioners for the current dofs.
      void
      reinit();

      /// The divergence terms' cell sums computed elsewhere (MatrixFreeRhs):
      /// (u, factor, increment_rhs, rotational_rhs or nullptr), into the
      /// locally owned vectors, before their compress().
      using DivergenceTerms = std::function<
        void(const VectorType &, const double, VectorType &, VectorType *)>;

      /// From the momentum solution u~^{n+1} (ghosted) at `time`: the
      /// increment phi for factor = -alpha0 chi / dt and the new pressure
      /// from p^n (both locally owned). The divergence terms by
      /// `divergence_terms` if given, else assembled with FEValues.
      void
      project(const VectorType      &velocity,
              const double           factor,
              const double           time,
              const VectorType      &pressure_n,
              VectorType            &increment,
              VectorType            &pressure,
              const DivergenceTerms &divergence_terms = {});

      /// CG iterations of the last increment solve.
      unsigned int
      iterations() const
      {
        return last_iterations;
      }

    private:
      /// Right-hand sides from div u^{n+1}: factor (div u, q) for the
      /// pressure increment and, if wanted, (mu div u, q) for the rotational
      /// correction, in one pass over the cells.
      void
      assemble_divergence_terms(const VectorType      &velocity,
                                const double           factor,
                                const double           time,
                                const DivergenceTerms &divergence_terms,
                                VectorType            &increment_rhs,
                                VectorType            *rotational_rhs);
      /// The same with FEValues, cell by cell, before the compress().
      void
      assemble_divergence_cells(const VectorType &velocity,
                                const double      factor,
                                const double      time,
                                VectorType       &increment_rhs,
                                VectorType       *rotational_rhs) const;

      unsigned int
      solve_cg(const dealii::TrilinosWrappers::SparseMatrix    &matrix,
               const dealii::TrilinosWrappers::PreconditionAMG &preconditioner,
               const VectorType                                &rhs,
               VectorType                                      &solution) const;
      /// The solves' stopping residual: the relative tolerance times |rhs|.
      double
      absolute_tolerance(const VectorType &rhs) const;
      void
      remove_mean(VectorType &v_owned, const VectorType &v_ghosted) const;

      const FlowDoFs<dim>      &dofs;
      const FlowParameters     &parameters;
      const MaterialModel<dim> &material;
      dealii::TimerOutput      &timer;

      dealii::TrilinosWrappers::SparseMatrix    laplace_matrix;
      dealii::TrilinosWrappers::SparseMatrix    mass_matrix;
      dealii::TrilinosWrappers::PreconditionAMG laplace_preconditioner;
      dealii::TrilinosWrappers::PreconditionAMG mass_preconditioner;
      /// 'matrix-free multigrid': the operators and preconditioners, in
      /// place of the four above (nullptr with 'AMG').
      std::unique_ptr<PressureMultigrid<dim>> multigrid;
      unsigned int                            last_iterations = 0;
    };
  } // namespace flow
} // namespace cellfront
