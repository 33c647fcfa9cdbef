#include <cellfront/core/vectorized_double.h>
#include <cellfront/flow/boundary_conditions.h>
#include <cellfront/flow/degree_dispatch.h>
#include <cellfront/flow/flow_dofs.h>
#include <cellfront/flow/pressure_multigrid.h>

#include <deal.II/base/mg_level_object.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/diagonal_matrix.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/precondition.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/mapping_q1.h>

#include <deal.II/matrix_free/fe_evaluation.h>
#include <deal.II/matrix_free/matrix_free.h>
#include <deal.II/matrix_free/tools.h>
#include <deal.II/multigrid/mg_base.h>
#include <deal.II/multigrid/mg_matrix.h>
#include <deal.II/multigrid/mg_smoother.h>
#include <deal.II/multigrid/mg_transfer_global_coarsening.h>
#include <deal.II/multigrid/multigrid.h>

#include <algorithm>
#include <vector>

namespace cellfront
{
  namespace flow
  {
    using namespace dealii;

    namespace
    {
      using LevelVector = LinearAlgebra::distributed::Vector<double>;

      // Smoothing range and eigenvalue estimate of the Chebyshev smoother,
      // step-75's.
      constexpr double       smoothing_range     = 20.;
      constexpr unsigned int eigenvalue_estimate = 20;

      /// One AMG V-cycle as the coarse solve.
      class CoarseAMG : public MGCoarseGridBase<LevelVector>
      {
      public:
        explicit CoarseAMG(const TrilinosWrappers::PreconditionAMG &amg)
          : amg(amg)
        {}

        void
        operator()(const unsigned int,
                   LevelVector       &dst,
                   const LevelVector &src) const override
        {
          amg.vmult(dst, src);
        }

      private:
        const TrilinosWrappers::PreconditionAMG &amg;
      };

      /// The constant-coefficient Laplacian (grad u, grad v) or mass (u, v)
      /// on the dofs `dof_index` of a MatrixFree, with the identity on the
      /// constrained rows. (deal.II 9.4's MatrixFreeOperators evaluate with
      /// the library's one-lane VectorizedArray whatever the MatrixFree's.)
      template <int dim, int degree, bool laplacian>
      class ConstantCoefficientOperator : public Subscriptor
      {
      public:
        using MatrixFreeType = MatrixFree<dim, double, core::VectorizedDouble>;
        using Evaluation     = FEEvaluation<dim,
                                        degree,
                                        degree + 1,
                                        1,
                                        double,
                                        core::VectorizedDouble>;

        void
        initialize(std::shared_ptr<const MatrixFreeType> matrix_free_in,
                   const unsigned int                    dof_index_in)
        {
          matrix_free      = std::move(matrix_free_in);
          dof_index        = dof_index_in;
          inverse_diagonal = std::make_shared<DiagonalMatrix<LevelVector>>();
          auto &diagonal   = inverse_diagonal->get_vector();
          initialize_dof_vector(diagonal);
          MatrixFreeTools::compute_diagonal(
            *matrix_free,
            diagonal,
            &ConstantCoefficientOperator::integrate,
            this,
            dof_index);
          for (auto &d : diagonal)
            d = std::abs(d) > 0. ? 1. / d : 1.;
        }

        void
        initialize_dof_vector(LevelVector &v) const
        {
          matrix_free->initialize_dof_vector(v, dof_index);
        }

        std::shared_ptr<DiagonalMatrix<LevelVector>>
        get_matrix_diagonal_inverse() const
        {
          return inverse_diagonal;
        }

        void
        vmult(LevelVector &dst, const LevelVector &src) const
        {
          matrix_free->cell_loop(&ConstantCoefficientOperator::apply_cells,
                                 this,
                                 dst,
                                 src,
                                 true);
          for (const unsigned int i :
               matrix_free->get_constrained_dofs(dof_index))
            dst.local_element(i) = src.local_element(i);
        }

        /// PreconditionChebyshev's interface: the size, and the diagonal
        /// (which it only reads when it is not given its own).
        types::global_dof_index
        m() const
        {
          return matrix_free->get_dof_handler(dof_index).n_dofs();
        }

        double
        el(const unsigned int i, const unsigned int j) const
        {
          Assert(i == j, ExcNotImplemented());
          (void)j;
          return 1. / inverse_diagonal->get_vector()(i);
        }

        void
        Tvmult(LevelVector &dst, const LevelVector &src) const
        {
          vmult(dst, src);
        }

        /// The operator's matrix into `matrix` (its sparsity made for the
        /// MatrixFree's constraints `constraints`).
        void
        compute_matrix(const AffineConstraints<double> &constraints,
                       TrilinosWrappers::SparseMatrix  &matrix) const
        {
          MatrixFreeTools::compute_matrix(
            *matrix_free,
            constraints,
            matrix,
            &ConstantCoefficientOperator::integrate,
            this,
            dof_index);
        }

      private:
        void
        integrate(Evaluation &phi) const
        {
          if constexpr (laplacian)
            {
              phi.evaluate(EvaluationFlags::gradients);
              for (unsigned int q = 0; q < phi.n_q_points; ++q)
                phi.submit_gradient(phi.get_gradient(q), q);
              phi.integrate(EvaluationFlags::gradients);
            }
          else
            {
              phi.evaluate(EvaluationFlags::values);
              for (unsigned int q = 0; q < phi.n_q_points; ++q)
                phi.submit_value(phi.get_value(q), q);
              phi.integrate(EvaluationFlags::values);
            }
        }

        void
        apply_cells(const MatrixFreeType                        &data,
                    LevelVector                                 &dst,
                    const LevelVector                           &src,
                    const std::pair<unsigned int, unsigned int> &cells) const
        {
          Evaluation phi(data, dof_index);
          for (unsigned int cell = cells.first; cell < cells.second; ++cell)
            {
              phi.reinit(cell);
              phi.read_dof_values(src);
              integrate(phi);
              phi.distribute_local_to_global(dst);
            }
        }

        std::shared_ptr<const MatrixFreeType>        matrix_free;
        unsigned int                                 dof_index = 0;
        std::shared_ptr<DiagonalMatrix<LevelVector>> inverse_diagonal;
      };

      template <int dim, int degree>
      class DegreeHierarchy : public PressureMultigrid<dim>
      {
      public:
        using VectorType      = typename PressureMultigrid<dim>::VectorType;
        using MatrixFreeType  = MatrixFree<dim, double, core::VectorizedDouble>;
        using LaplaceOperator = ConstantCoefficientOperator<dim, degree, true>;
        using MassOperator    = ConstantCoefficientOperator<dim, degree, false>;
        using Smoother        = PreconditionChebyshev<LaplaceOperator,
                                               LevelVector,
                                               DiagonalMatrix<LevelVector>>;
        using Transfer        = MGTransferGlobalCoarsening<dim, LevelVector>;

        DegreeHierarchy(const FlowDoFs<dim> &dofs,
                        const bool           with_mass,
                        const unsigned int   smoother_degree);

        unsigned int
        solve_laplace(const VectorType  &rhs,
                      VectorType        &solution,
                      const double       tolerance,
                      const unsigned int max_iterations) const override;
        unsigned int
        solve_mass(const VectorType  &rhs,
                   VectorType        &solution,
                   const double       tolerance,
                   const unsigned int max_iterations) const override;

      private:
        const DoFHandler<dim> &
        dof_handler(const unsigned int level) const
        {
          return level + 1 == triangulations.size() ? dofs.pressure :
                                                      *coarse_dofs[level];
        }

        void
        assemble_coarse_matrix();

        template <typename Operator, typename Preconditioner>
        unsigned int
        solve(const Operator       &op,
              const Preconditioner &preconditioner,
              const VectorType     &rhs,
              VectorType           &solution,
              const double          tolerance,
              const unsigned int    max_iterations) const;

        const FlowDoFs<dim>                                   &dofs;
        MappingQ1<dim>                                         mapping;
        FE_Q<dim>                                              fe;
        std::vector<std::shared_ptr<const Triangulation<dim>>> triangulations;
        /// The coarser levels' dofs (the finest level's are dofs.pressure).
        std::vector<std::unique_ptr<DoFHandler<dim>>>       coarse_dofs;
        MGLevelObject<AffineConstraints<double>>            constraints;
        MGLevelObject<LaplaceOperator>                      operators;
        MassOperator                                        mass;
        MGLevelObject<MGTwoLevelTransfer<dim, LevelVector>> transfers;
        std::unique_ptr<Transfer>                           transfer;
        mg::Matrix<LevelVector>                             level_matrices;
        MGLevelObject<typename Smoother::AdditionalData>    smoother_data;
        mg::SmootherRelaxation<Smoother, LevelVector>       smoother;
        TrilinosWrappers::SparseMatrix                      coarse_matrix;
        TrilinosWrappers::PreconditionAMG                   coarse_amg;
        std::unique_ptr<CoarseAMG>                          coarse_solve;
        std::unique_ptr<Multigrid<LevelVector>>             multigrid;
        std::unique_ptr<PreconditionMG<dim, LevelVector, Transfer>>
          preconditioner;
      };



      template <int dim, int degree>
      DegreeHierarchy<dim, degree>::DegreeHierarchy(
        const FlowDoFs<dim> &dofs,
        const bool           with_mass,
        const unsigned int   smoother_degree)
        : dofs(dofs)
        , fe(degree)
      {
        triangulations = MGTransferGlobalCoarseningTools::
          create_geometric_coarsening_sequence(dofs.triangulation);
        const unsigned int finest = triangulations.size() - 1;

        coarse_dofs.resize(finest);
        constraints.resize(0, finest);
        operators.resize(0, finest);
        transfers.resize(0, finest);
        smoother_data.resize(0, finest);

        typename MatrixFreeType::AdditionalData data;
        data.mapping_update_flags
          = update_values | update_gradients | update_JxW_values;
        const QGauss<1> quadrature(degree + 1);
        for (unsigned int level = 0; level <= finest; ++level)
          {
            auto matrix_free = std::make_shared<MatrixFreeType>();
            if (level < finest)
              {
                coarse_dofs[level]
                  = std::make_unique<DoFHandler<dim>>(*triangulations[level]);
                coarse_dofs[level]->distribute_dofs(fe);
                make_increment_constraints(*coarse_dofs[level],
                                           dofs.boundary_conditions,
                                           constraints[level]);
                matrix_free->reinit(mapping,
                                    *coarse_dofs[level],
                                    constraints[level],
                                    quadrature,
                                    data);
              }
            else
              {
                // The pressure's own constraints beside the increment's:
                // the mass operator is dof index 1 of the same MatrixFree.
                constraints[level].copy_from(dofs.increment_constraints);
                const std::vector<const DoFHandler<dim> *> handlers
                  = {&dofs.pressure, &dofs.pressure};
                const std::vector<const AffineConstraints<double> *> fine
                  = {&dofs.increment_constraints, &dofs.pressure_constraints};
                matrix_free->reinit(mapping, handlers, fine, quadrature, data);
                if (with_mass)
                  {
                    mass.initialize(matrix_free, 1);
                  }
              }
            operators[level].initialize(matrix_free, 0);
          }

        for (unsigned int level = 1; level <= finest; ++level)
          transfers[level].reinit_geometric_transfer(dof_handler(level),
                                                     dof_handler(level - 1),
                                                     constraints[level],
                                                     constraints[level - 1]);
        transfer = std::make_unique<Transfer>(
          transfers,
          [this](const unsigned int level, LevelVector &v) {
            operators[level].initialize_dof_vector(v);
          });

        for (unsigned int level = 0; level <= finest; ++level)
          {
            smoother_data[level].degree              = smoother_degree;
            smoother_data[level].smoothing_range     = smoothing_range;
            smoother_data[level].eig_cg_n_iterations = eigenvalue_estimate;
            smoother_data[level].preconditioner
              = operators[level].get_matrix_diagonal_inverse();
          }
        smoother.initialize(operators, smoother_data);
        level_matrices.initialize(operators);

        assemble_coarse_matrix();
        coarse_solve = std::make_unique<CoarseAMG>(coarse_amg);
        multigrid    = std::make_unique<Multigrid<LevelVector>>(level_matrices,
                                                             *coarse_solve,
                                                             *transfer,
                                                             smoother,
                                                             smoother);
        preconditioner
          = std::make_unique<PreconditionMG<dim, LevelVector, Transfer>>(
            dofs.pressure,
            *multigrid,
            *transfer);
      }



      template <int dim, int degree>
      void
      DegreeHierarchy<dim, degree>::assemble_coarse_matrix()
      {
        // The coarsest mesh is the channel's coarse mesh: its matrix is
        // small.
        const DoFHandler<dim> &coarse = dof_handler(0);
        IndexSet               relevant;
        DoFTools::extract_locally_relevant_dofs(coarse, relevant);
        const MPI_Comm                    communicator = dofs.mpi_communicator;
        TrilinosWrappers::SparsityPattern sp(coarse.locally_owned_dofs(),
                                             coarse.locally_owned_dofs(),
                                             relevant,
                                             communicator);
        DoFTools::make_sparsity_pattern(coarse,
                                        sp,
                                        constraints[0],
                                        false,
                                        Utilities::MPI::this_mpi_process(
                                          communicator));
        sp.compress();
        coarse_matrix.reinit(sp);
        operators[0].compute_matrix(constraints[0], coarse_matrix);
        coarse_amg.initialize(coarse_matrix, pressure_amg_data(degree));
      }



      template <int dim, int degree>
      template <typename Operator, typename Preconditioner>
      unsigned int
      DegreeHierarchy<dim, degree>::solve(
        const Operator       &op,
        const Preconditioner &preconditioner,
        const VectorType     &rhs,
        VectorType           &solution,
        const double          tolerance,
        const unsigned int    max_iterations) const
      {
        // The Trilinos vectors and the MatrixFree's hold the same locally
        // owned dofs in the same order. The ghosts differ between the
        // operators (the Laplacian's and the mass's constraints), so each
        // solve has vectors of its operator's partition.
        LevelVector src_level, dst_level;
        op.initialize_dof_vector(src_level);
        op.initialize_dof_vector(dst_level);
        std::copy(rhs.begin(), rhs.end(), src_level.begin());
        dst_level = 0.;
        SolverControl         control(max_iterations, tolerance);
        SolverCG<LevelVector> cg(control);
        cg.solve(op, dst_level, src_level, preconditioner);

        solution.reinit(rhs);
        std::copy(dst_level.begin(), dst_level.end(), solution.begin());
        return control.last_step();
      }



      template <int dim, int degree>
      unsigned int
      DegreeHierarchy<dim, degree>::solve_laplace(
        const VectorType  &rhs,
        VectorType        &solution,
        const double       tolerance,
        const unsigned int max_iterations) const
      {
        return solve(operators[operators.max_level()],
                     *preconditioner,
                     rhs,
                     solution,
                     tolerance,
                     max_iterations);
      }



      template <int dim, int degree>
      unsigned int
      DegreeHierarchy<dim, degree>::solve_mass(
        const VectorType  &rhs,
        VectorType        &solution,
        const double       tolerance,
        const unsigned int max_iterations) const
      {
        return solve(mass,
                     *mass.get_matrix_diagonal_inverse(),
                     rhs,
                     solution,
                     tolerance,
                     max_iterations);
      }
    } // namespace



    template <int dim>
    std::unique_ptr<PressureMultigrid<dim>>
    PressureMultigrid<dim>::create(const FlowDoFs<dim> &dofs,
                                   const bool           with_mass,
                                   const unsigned int   smoother_degree)
    {
      std::unique_ptr<PressureMultigrid<dim>> result;
      dispatch_degree<2, 4>(
        dofs.fe_velocity.degree,
        [&](const auto velocity_degree) {
          result = std::make_unique<
            DegreeHierarchy<dim, decltype(velocity_degree)::value - 1>>(
            dofs,
            with_mass,
            smoother_degree);
        },
        "flow solver/pressure preconditioner = matrix-free multigrid");
      return result;
    }



    TrilinosWrappers::PreconditionAMG::AdditionalData
    pressure_amg_data(const unsigned int degree)
    {
      TrilinosWrappers::PreconditionAMG::AdditionalData amg;
      amg.elliptic              = true;
      amg.higher_order_elements = degree > 1;
      amg.smoother_sweeps       = 2;
      amg.aggregation_threshold = 0.02;
      return amg;
    }

    template class PressureMultigrid<2>;
    template class PressureMultigrid<3>;
  } // namespace flow
} // namespace cellfront
