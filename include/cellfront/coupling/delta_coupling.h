#pragma once

#include <cellfront/coupling/delta_kernel.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <deal.II/dofs/dof_handler.h>

#include <deal.II/fe/fe_update_flags.h>

#include <memory>
#include <string>
#include <vector>

namespace cellfront
{
  namespace coupling
  {
    /**
     * Transfer between Lagrangian markers and the finite-element velocity.
     *
     * 'regularized delta' (default): every marker X carries the weights
     *   w_q = D(x_q - X) JxW_q   (D = tensor product of a 1D DeltaKernel of
     *                             width h_e, the default kernel unless one
     *                             is given; half-width
     *                             kernel->support(h_e)),
     * at the quadrature points x_q of the cells its kernel covers, then
     * corrected by a linear factor so that the discrete weights integrate
     * 1 and (x - X) exactly (a quadrature over finite-element cells does
     * not do either by itself). Interpolation is U(X) = sum_q w_q u_h(x_q);
     * spreading adds F . sum_q w_q phi_i(x_q) to the momentum right-hand
     * side. Both use the same weights, so spreading is the adjoint of
     * interpolation, total force is conserved and linear fields are
     * interpolated exactly.
     *
     * 'point evaluation': no regularization, U(X) = u_h(X) and the force is
     * a point load F . phi_i(X).
     *
     * Markers are replicated on every rank; each rank visits its own cells
     * and the partial sums are reduced.
     */
    template <int dim>
    class DeltaCoupling
    {
    public:
      using VectorType = dealii::TrilinosWrappers::MPI::Vector;

      enum class Method
      {
        regularized_delta,
        point_evaluation
      };

      /// `kernel_width` is the width parameter h_e of `kernel`;
      /// `quadrature_points` the Gauss points per direction and cell on which
      /// the regularized delta is sampled.
      DeltaCoupling(const dealii::DoFHandler<dim>     &velocity_dofs,
                    const Method                       method,
                    const double                       kernel_width,
                    const unsigned int                 quadrature_points,
                    std::shared_ptr<const DeltaKernel> kernel);

      /// The same with the default kernel (delta_kernels().default_name()).
      DeltaCoupling(const dealii::DoFHandler<dim> &velocity_dofs,
                    const Method                   method,
                    const double                   kernel_width,
                    const unsigned int             quadrature_points);

      /// Regularized delta: sample the kernel with `points` Gauss points
      /// per direction, instead of the constructor's, in the cells of half
      /// `cell_size` or less (the contact zone's, finer than the front
      /// band's `cell_size`), where the kernel spans many cells; 0: the same
      /// everywhere. Takes effect at the next reinit().
      void
      set_finer_cell_quadrature(const double       cell_size,
                                const unsigned int points);

      /// Weights for these marker positions (all fronts concatenated).
      void
      reinit(const std::vector<dealii::Point<dim>> &markers);

      /// U(X_m) for every marker; `velocity` is ghosted.
      void
      interpolate(const VectorType                    &velocity,
                  std::vector<dealii::Tensor<1, dim>> &marker_velocities) const;

      /// grad U(X_m) for every marker (the same weights applied to the
      /// gradient of u_h); `velocity` is ghosted.
      void
      interpolate_gradient(
        const VectorType                    &velocity,
        std::vector<dealii::Tensor<2, dim>> &marker_gradients) const;

      /// Add the marker forces to a momentum right-hand side (not yet
      /// compressed: the caller compresses).
      void
      spread(const std::vector<dealii::Tensor<1, dim>> &forces,
             const dealii::AffineConstraints<double>   &constraints,
             VectorType                                &rhs) const;

      /// For a scalar element: add sum_m G_m . sum_q w_q grad phi_i(x_q), the
      /// weak form of div(sum_m G_m delta(x - X_m)), to a right-hand side
      /// (regularized delta only; not compressed).
      void
      spread_gradient(const std::vector<dealii::Tensor<1, dim>> &G,
                      const dealii::AffineConstraints<double>   &constraints,
                      VectorType                                &rhs) const;

      /// The kernel half-width parameter h_e in solver units.
      double
      kernel_width() const
      {
        return h;
      }

      /// The half-width of the kernel's support in solver units,
      /// kernel().support(kernel_width()): a marker affects the fluid only
      /// closer than this in every direction.
      double
      support_radius() const
      {
        return delta_kernel->support(h);
      }

      /// The 1D kernel.
      const DeltaKernel &
      kernel() const
      {
        return *delta_kernel;
      }

    private:
      struct CellEntry
      {
        typename dealii::DoFHandler<dim>::active_cell_iterator cell;
        /// Per contribution: its marker, and its weights at the points
        /// where the cell is evaluated. Regularized delta: every Gauss
        /// point of the cell, contribution k's weights at
        /// weight[k n_q + q] (zeros included: dense rows, no indices).
        /// Point evaluation: one point per contribution, at unit_points[k]
        /// (reference coordinates), weight[k].
        std::vector<unsigned int>       marker;
        std::vector<double>             weight;
        std::vector<dealii::Point<dim>> unit_points;
        /// Regularized delta: the Gauss points per direction of the cell.
        unsigned int points_1d = 0;
      };

      /// Call body(entry, fe_values) for every cell entry, fe_values
      /// reinitialized on the entry's cell with `flags` at its evaluation
      /// points (the Gauss points, or the markers' unit points).
      template <typename Body>
      void
      for_each_entry(const dealii::UpdateFlags flags, Body body) const;

      /// The weights of a contribution of `entry`: its cell's n_q
      /// (regularized delta) or 1.
      unsigned int
      points_per_contribution(const CellEntry &entry) const;
      /// The Gauss points per direction for `cell`.
      unsigned int
      entry_quadrature(
        const typename dealii::DoFHandler<dim>::active_cell_iterator &cell)
        const;
      /// The evaluation point of contribution k's first weight.
      unsigned int
      first_point_of(const unsigned int k) const
      {
        return method == Method::regularized_delta ? 0 : k;
      }

      /// Per marker, `values_per_marker` weighted sums over its
      /// contributions of a field that at_points(fe_values, cell values of
      /// `vector`, values) evaluates at every point of a cell (`values`:
      /// points x values_per_marker, zeroed); reduced over all ranks.
      template <unsigned int values_per_marker, typename AtPoints>
      std::vector<double>
      sum_over_contributions(const VectorType         &vector,
                             const dealii::UpdateFlags flags,
                             AtPoints                  at_points) const;

      /// Spread one vector per marker: per cell, the weighted vectors summed
      /// at each point (v_q), then entry i of the cell's right-hand side
      /// += test(fe_values, v_q, i, q) over the points; added to `rhs`
      /// through `constraints`.
      template <typename Test>
      void
      spread_vectors(const std::vector<dealii::Tensor<1, dim>> &vectors,
                     const dealii::UpdateFlags                  flags,
                     const dealii::AffineConstraints<double>   &constraints,
                     VectorType                                &rhs,
                     Test                                       test) const;

      void
      reinit_regularized(const std::vector<dealii::Point<dim>> &markers);
      void
      reinit_point_evaluation(const std::vector<dealii::Point<dim>> &markers);

      const dealii::DoFHandler<dim>           &dofs;
      const Method                             method;
      const double                             h;
      const std::shared_ptr<const DeltaKernel> delta_kernel;
      const unsigned int                       n_quadrature;
      double                                   finer_than   = 0.;
      unsigned int                             finer_points = 0;
      unsigned int                             n_markers    = 0;
      std::vector<CellEntry>                   entries;
    };
  } // namespace coupling
} // namespace cellfront
