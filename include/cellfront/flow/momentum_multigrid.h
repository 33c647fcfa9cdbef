#pragma once

#include <cellfront/flow/momentum_operator.h>

#include <deal.II/base/subscriptor.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/diagonal_matrix.h>
#include <deal.II/lac/precondition.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/mapping_q1.h>

#include <deal.II/multigrid/mg_transfer_global_coarsening.h>

#include <memory>
#include <vector>

namespace cellfront
{
  namespace flow
  {
    template <int dim>
    class FlowDoFs;
    template <int dim>
    class MaterialModel;

    /**
     * The matrix-free momentum operator of the velocity space Q_k^dim and
     * a two-level preconditioner for it on the same mesh (polynomial
     * coarsening, as in deal.II's step-75): Chebyshev smoothing with the
     * operator's inverse diagonal on Q_k, the residual restricted to Q_1^dim
     * (MGTwoLevelTransfer), one V-cycle of ML AMG there on the assembled
     * Q_1 matrix of the same bilinear form (with the rigid motions as its
     * near-null space), the correction prolongated and smoothed again. The
     * Q_1 matrix has about 1/30 of the Q_2 matrix's entries in 3D.
     * Coefficients on both levels come from the material at that level's
     * quadrature points. The cycle is symmetric when the operator is (no
     * do-nothing side): CG may use it.
     */
    template <int dim>
    class MomentumMultigrid : public dealii::Subscriptor
    {
    public:
      using VectorType = typename MomentumOperator<dim>::VectorType;

      /// For the current dofs of `dofs` (its velocity constraints give
      /// which dofs are constrained; their values are ignored) and the
      /// do-nothing sides `do_nothing_sides`. `coarse_size`: rows of the
      /// AMG's coarsest level; `smoother_degree`: the Chebyshev degree;
      /// `smoothed_aggregation`: the AMG's (else plain aggregation).
      void
      reinit(const FlowDoFs<dim>                           &dofs,
             const std::vector<dealii::types::boundary_id> &do_nothing_sides,
             const unsigned int                             coarse_size,
             const unsigned int                             smoother_degree = 4,
             const bool smoothed_aggregation = true);

      /// The fine operator's coefficients at `time` for the mass
      /// coefficient alpha0 / dt. The preconditioner stays as last built: it
      /// is then the two-level cycle of an older operator, which stays a
      /// good preconditioner while the coefficients change little (the
      /// rebuilds: MomentumSolver).
      void
      set_operator(const MaterialModel<dim> &material,
                   const double              time,
                   const double              mass_coefficient);

      /// The preconditioner anew for the operator of the last
      /// set_operator() (with the material as it is now, at that time):
      /// the cycle's copy of the fine operator and its inverse diagonal,
      /// the smoother's eigenvalue bounds, the coarse coefficients, the
      /// coarse matrix and its AMG.
      void
      rebuild_preconditioner();

      const MomentumOperator<dim> &
      fine_operator() const
      {
        return fine;
      }

      /// dst = P^{-1} src: one two-level V-cycle from zero (the identity on
      /// the constrained dofs).
      void
      vmult(VectorType &dst, const VectorType &src) const;

      dealii::types::global_dof_index
      n_coarse_dofs() const
      {
        return coarse_dofs.n_dofs();
      }

    private:
      dealii::MappingQ1<dim>                 mapping;
      std::unique_ptr<dealii::FESystem<dim>> coarse_fe;
      dealii::DoFHandler<dim>                coarse_dofs;
      /// The constraints of both levels without inhomogeneities.
      dealii::AffineConstraints<double> fine_constraints, coarse_constraints;
      MomentumOperator<dim>             fine, coarse;
      /// The fine operator as at the last rebuild_preconditioner(): the
      /// operator of the cycle (smoother and residual), as the AMG path's
      /// AMG is built on a copy of the matrix. The cycle is then the exact
      /// two-level cycle of an older operator, its Chebyshev polynomial on
      /// that operator's own spectrum. The smoother on the current operator
      /// with the older diagonal would evaluate it outside its interval
      /// where a cell of larger viscosity has moved onto the dofs (D^{-1} A
      /// grows there by up to the viscosity ratio) and amplify the error:
      /// the failure doc/benchmarks/momentum_solver.md describes for an AMG
      /// that was built on the matrix itself.
      MomentumOperator<dim>                       smoothing_operator;
      dealii::MGTwoLevelTransfer<dim, VectorType> transfer;

      using Smoother
        = dealii::PreconditionChebyshev<MomentumOperator<dim>,
                                        VectorType,
                                        dealii::DiagonalMatrix<VectorType>>;
      Smoother smoother;
      /// What set_operator() was given, for rebuild_preconditioner().
      const MaterialModel<dim> *material         = nullptr;
      double                    time             = 0.;
      double                    mass_coefficient = 0.;

      dealii::TrilinosWrappers::SparseMatrix    coarse_matrix;
      dealii::TrilinosWrappers::PreconditionAMG coarse_amg;
      std::vector<double>                       null_space;
      unsigned int                              coarse_size          = 100;
      unsigned int                              smoother_degree      = 4;
      bool                                      smoothed_aggregation = true;

      /// The cycle's work vectors.
      mutable VectorType residual, coarse_residual, coarse_correction;
    };
  } // namespace flow
} // namespace cellfront
