#pragma once

#include <cellfront/core/vectorized_double.h>

#include <deal.II/base/subscriptor.h>
#include <deal.II/base/table.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/mapping.h>

#include <deal.II/matrix_free/fe_evaluation.h>
#include <deal.II/matrix_free/matrix_free.h>

#include <functional>
#include <memory>
#include <utility>
#include <vector>

namespace cellfront
{
  namespace flow
  {
    template <int dim>
    class MaterialModel;

    /**
     * The momentum operator of a step with explicit (or no) convection,
     * without a matrix:
     *   (u, v) -> (rho alpha0/dt u, v) + (mu (grad u + grad u^T), grad v),
     * evaluated cell batch by cell batch by sum factorization (deal.II's
     * MatrixFree and FEEvaluation). rho alpha0/dt and mu are evaluated once,
     * at the quadrature points, and kept per cell batch. It is the bilinear
     * form of ViscousTerm's volume part with TimeDerivativeTerm's mass
     * coefficient, on the same Gauss points (degree + 1 per direction), and
     * ViscousTerm's face term -(mu (grad u)^T n, v) on the do-nothing sides
     * (with the material's mu at the face points), on the boundary faces
     * alone (MatrixFree's loop over cells and boundary faces); the diagonal
     * and the matrix add each such face's matrix to its cell's.
     */
    template <int dim>
    class MomentumOperator : public dealii::Subscriptor
    {
    public:
      using VectorType = dealii::LinearAlgebra::distributed::Vector<double>;
      /// Four cells a batch (core/vectorized_double.h).
      using MatrixFreeType
        = dealii::MatrixFree<dim, double, core::VectorizedDouble>;

      /// A further space on the same mesh that right-hand sides evaluated
      /// with the operator's coefficients need (MatrixFreeRhs: the pressure
      /// with the increment's and its own constraints), as the MatrixFree's
      /// dof index 1, 2, ... in the order given.
      struct ExtraSpace
      {
        const dealii::DoFHandler<dim>           *dof_handler;
        const dealii::AffineConstraints<double> *constraints;
      };

      /// For the velocity dofs and their constraints (hanging nodes,
      /// Dirichlet sides, periodicity; inhomogeneities are ignored), with the
      /// do-nothing sides `do_nothing_sides` and the spaces `extra_spaces`.
      void
      reinit(const dealii::Mapping<dim>                    &mapping,
             const dealii::DoFHandler<dim>                 &dof_handler,
             const dealii::AffineConstraints<double>       &constraints,
             const std::vector<dealii::types::boundary_id> &do_nothing_sides
             = {},
             const std::vector<ExtraSpace> &extra_spaces = {});

      /// On the MatrixFree of `other` (shared, not copied: the same mesh,
      /// dofs, constraints and do-nothing sides), without coefficients.
      void
      reinit(const MomentumOperator &other);

      /// The coefficients of `other`, an operator on the same MatrixFree:
      /// what set_coefficients() with other's arguments would give, without
      /// evaluating the material again.
      void
      copy_coefficients(const MomentumOperator &other);

      /// rho alpha0/dt and mu from the material at `time`, at every
      /// quadrature point (and mu at the do-nothing faces' points), for the
      /// mass coefficient alpha0 / dt.
      void
      set_coefficients(const MaterialModel<dim> &material,
                       const double              time,
                       const double              mass_coefficient);

      void
      initialize_dof_vector(VectorType &v) const;

      /// dst = A src on the unconstrained dofs; dst = src on the constrained
      /// ones (the identity there, as for a Dirichlet row).
      void
      vmult(VectorType &dst, const VectorType &src) const;

      /// dst -= A u on the unconstrained dofs, with u read as it is on every
      /// cell dof, constrained or not (no constraint applied on reading):
      /// for u holding the Dirichlet values on the constrained dofs and 0
      /// elsewhere, the Dirichlet values' part of the right-hand side, as
      /// AffineConstraints::distribute_local_to_global() with the cell
      /// matrix gives it. u must have its ghost values.
      void
      subtract_plain(const VectorType &u, VectorType &dst) const;

      /// Of the last set_coefficients(), per cell batch and quadrature
      /// point: rho, and mu; the smallest rho at a quadrature point of any
      /// rank.
      const core::VectorizedDouble &
      point_density(const unsigned int batch, const unsigned int q) const
      {
        return rho_table(batch, q);
      }
      const core::VectorizedDouble &
      point_viscosity(const unsigned int batch, const unsigned int q) const
      {
        return viscosity(batch, q);
      }
      double
      minimal_density() const
      {
        return min_density;
      }

      /// The diagonal of the operator with the constraints applied (1 on
      /// the constrained dofs), as vmult() applies it. Each cell's part is
      /// kept and computed anew only where the coefficients changed since
      /// the last call (for the same constraints, on the same mesh).
      void
      compute_diagonal(const dealii::AffineConstraints<double> &constraints,
                       VectorType                              &diagonal) const;

      /// The operator as a matrix on `constraints` (the ones of reinit()
      /// without inhomogeneities), into a matrix with the sparsity of the
      /// dofs and those constraints; 1 on the constrained rows' diagonal.
      void
      compute_matrix(const dealii::AffineConstraints<double> &constraints,
                     dealii::TrilinosWrappers::SparseMatrix  &matrix) const;

      /// The size, for deal.II's PreconditionChebyshev; its el() is never
      /// called when it is given the inverse diagonal.
      dealii::types::global_dof_index
      m() const
      {
        return matrix_free->get_dof_handler().n_dofs();
      }
      double
      el(const unsigned int, const unsigned int) const
      {
        AssertThrow(false,
                    dealii::ExcMessage("MomentumOperator has no entries: "
                                       "use compute_diagonal()."));
        return 0.;
      }

      /// Whether the operator is symmetric: no do-nothing side.
      bool
      symmetric() const
      {
        return do_nothing_sides.empty();
      }

      const MatrixFreeType &
      get_matrix_free() const
      {
        return *matrix_free;
      }

      template <int degree>
      using CellEvaluation = dealii::FEEvaluation<dim,
                                                  degree,
                                                  degree + 1,
                                                  dim,
                                                  double,
                                                  core::VectorizedDouble>;
      template <int degree>
      using FaceEvaluation = dealii::FEFaceEvaluation<dim,
                                                      degree,
                                                      degree + 1,
                                                      dim,
                                                      double,
                                                      core::VectorizedDouble>;

    private:
      /// The operator on one cell batch, from phi's dof values into them.
      template <int degree>
      void
      apply_local(CellEvaluation<degree> &phi) const;

      /// apply_local()'s work at the points from `first_point` on, in place,
      /// where the batch's cells are axis-aligned boxes.
      template <int degree>
      void
      apply_points_cartesian(CellEvaluation<degree> &phi,
                             const unsigned int      batch,
                             const unsigned int      first_point) const;

      /// The do-nothing face term on one boundary face batch, from phi's
      /// dof values (the cell's) into them; mu from face_viscosity[row].
      template <int degree>
      void
      apply_face_local(FaceEvaluation<degree> &phi, const int row) const;

      /// dst (+ or -) = A src: the cells' loop, with the boundary faces'
      /// where there are do-nothing sides (dst zeroed first unless
      /// `subtract_plain`, as apply_cells()).
      template <int degree, bool subtract_plain>
      void
      apply(VectorType &dst, const VectorType &src) const;

      /// The do-nothing face term of apply_cells() on the boundary faces.
      template <int degree, bool subtract_plain>
      void
      apply_boundary_faces(
        const MatrixFreeType                        &data,
        VectorType                                  &dst,
        const VectorType                            &src,
        const std::pair<unsigned int, unsigned int> &faces) const;

      /// The inner faces carry no term.
      void
      skip_inner_faces(const MatrixFreeType &,
                       VectorType &,
                       const VectorType &,
                       const std::pair<unsigned int, unsigned int> &) const
      {}

      /// dst += A src on the batches; with `subtract_plain`, dst -= A src
      /// with src read without constraints.
      template <int degree, bool subtract_plain>
      void
      apply_cells(const MatrixFreeType                        &data,
                  VectorType                                  &dst,
                  const VectorType                            &src,
                  const std::pair<unsigned int, unsigned int> &batches) const;

      /// cell_matrix(cell, matrix, dof_indices) for every locally owned
      /// cell of the batches that `selected` takes (all without it), with
      /// its matrix of the operator in the element's numbering (constraints
      /// not applied); `cell` counts batch * lanes + lane.
      void
      for_each_cell_matrix(
        const std::function<void(
          const unsigned int,
          const dealii::FullMatrix<double> &,
          const std::vector<dealii::types::global_dof_index> &)> &cell_matrix,
        const std::function<bool(const unsigned int)> &selected = {}) const;

      /// f(std::integral_constant<int, degree>()) for the element's degree.
      template <typename F>
      void
      with_degree(const F &f) const;

      /// Every coefficient table empty (before set_coefficients()).
      void
      clear_coefficients();

      /// Shared by operators of the same space with other coefficients.
      std::shared_ptr<MatrixFreeType>         matrix_free;
      std::vector<dealii::types::boundary_id> do_nothing_sides;
      /// Per cell batch and quadrature point: rho alpha0/dt, mu and rho.
      dealii::Table<2, core::VectorizedDouble> reaction, viscosity, rho_table;
      double                                   min_density = 1.;
      /// Per boundary face batch (from the first after the inner ones): the
      /// row of face_viscosity with mu at its points, or -1 if its side is
      /// not a do-nothing side; the cell batches with such a face.
      std::vector<int>          boundary_face_row;
      std::vector<unsigned int> do_nothing_cell_batches;
      /// Per cell batch: whether set_coefficients() changed its coefficients
      /// (or it has do-nothing faces); per cell (batch * lanes + lane): its
      /// part of the diagonal, (dof, value) pairs, empty until computed.
      std::vector<bool> batch_changed;
      mutable std::vector<
        std::vector<std::pair<dealii::types::global_dof_index, double>>>
                                                                 diagonal_parts;
      std::vector<dealii::AlignedVector<core::VectorizedDouble>> face_viscosity;
    };
  } // namespace flow
} // namespace cellfront
