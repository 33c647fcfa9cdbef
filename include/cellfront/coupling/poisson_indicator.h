#pragma once

#include <cellfront/coupling/indicator.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>
#include <deal.II/lac/trilinos_vector.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_q.h>

#include <boost/signals2/connection.hpp>

namespace cellfront
{
  namespace coupling
  {
    /**
     * The paper's construction (Tryggvason et al.): lap I = div G with
     * G = -sum_l D(x - x_l) n_l dA_l over the front's pieces (segments at
     * their midpoints in 2D, triangles at their centroids in 3D), solved for a
     * Q1 field on the flow's mesh at every update() (CG with AMG; matrix and
     * preconditioner are rebuilt only when the mesh changes) and clipped to
     * [0, 1]. I = 0 on the walls, and on the other sides unless periodic.
     */
    template <int dim>
    class PoissonIndicator : public Indicator<dim>
    {
    public:
      using typename Indicator<dim>::CellIterator;
      using typename Indicator<dim>::Cells;

      explicit PoissonIndicator(const IndicatorSetup<dim> &setup);
      ~PoissonIndicator() override;

      void
      update(const Cells &cells) override;

      void
      values(const CellIterator                    &cell,
             const std::vector<dealii::Point<dim>> &points,
             std::vector<double>                   &cytoplasm,
             std::vector<double>                   &nucleus) const override;

    private:
      void
      setup_space();
      /// The field of the pieces at x carrying G (none: I = 0).
      void
      solve(const std::vector<dealii::Point<dim>>     &x,
            const std::vector<dealii::Tensor<1, dim>> &G,
            dealii::TrilinosWrappers::MPI::Vector     &field);

      const IndicatorSetup<dim>                 setup;
      bool                                      space_valid = false;
      dealii::FE_Q<dim>                         fe{1};
      dealii::DoFHandler<dim>                   dofs;
      dealii::AffineConstraints<double>         constraints;
      dealii::TrilinosWrappers::SparseMatrix    matrix;
      dealii::TrilinosWrappers::PreconditionAMG preconditioner;
      dealii::TrilinosWrappers::MPI::Vector     cytoplasm_field, nucleus_field;
      boost::signals2::connection               mesh_changed;
    };
  } // namespace coupling
} // namespace cellfront
