#pragma once

#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>

namespace cellfront
{
  namespace flow
  {
    template <int dim>
    class FlowDoFs;

    /**
     * The projection step's two pressure solves without a matrix on the
     * pressure's mesh, for pressure degrees 1 to 3:
     * - the increment's Laplacian (with the increment's constraints) by CG,
     *   preconditioned by one V-cycle of geometric multigrid with global
     *   coarsening (deal.II's MGTransferGlobalCoarsening, as in step-75:
     *   level l is the whole mesh coarsened max_level - l times, each level
     *   with its own hanging-node, open-side and periodicity constraints),
     *   Chebyshev smoothing with the inverse diagonal, and one ML AMG cycle
     *   on the matrix of the coarsest mesh (the channel's coarse cells);
     * - the pressure's mass matrix (with its own constraints) by CG with the
     *   inverse diagonal: diagonally scaled, the Q_k mass matrix has a
     *   condition number bounded independently of h.
     * Both operators are the constant-coefficient ones of
     * PressureProjection, applied cell by cell. create() builds it for one
     * mesh; a new mesh needs a new one.
     */
    template <int dim>
    class PressureMultigrid
    {
    public:
      using VectorType = dealii::TrilinosWrappers::MPI::Vector;

      virtual ~PressureMultigrid() = default;

      /// The levels, operators and preconditioners for the current dofs
      /// (the mass operator only if `with_mass`), with Chebyshev smoothing
      /// of degree `smoother_degree`.
      static std::unique_ptr<PressureMultigrid>
      create(const FlowDoFs<dim> &dofs,
             const bool           with_mass,
             const unsigned int   smoother_degree);

      /// CG on the increment's Laplacian to `tolerance` (absolute) from
      /// zero; `rhs` and `solution` locally owned. Returns the iterations.
      virtual unsigned int
      solve_laplace(const VectorType  &rhs,
                    VectorType        &solution,
                    const double       tolerance,
                    const unsigned int max_iterations) const = 0;

      /// The same for the pressure's mass matrix.
      virtual unsigned int
      solve_mass(const VectorType  &rhs,
                 VectorType        &solution,
                 const double       tolerance,
                 const unsigned int max_iterations) const = 0;
    };

    /// The ML AMG settings of a pressure Laplacian of degree `degree`
    /// (PressureProjection's, and the multigrid's coarsest level).
    dealii::TrilinosWrappers::PreconditionAMG::AdditionalData
    pressure_amg_data(const unsigned int degree);
  } // namespace flow
} // namespace cellfront
