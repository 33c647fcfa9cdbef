#include <cellfront/flow/degree_dispatch.h>
#include <cellfront/flow/material_model.h>
#include <cellfront/flow/momentum_operator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <algorithm>
#include <limits>
#include <map>
#include <memory>
#include <tuple>
#include <type_traits>
#include <vector>

namespace cellfront
{
  namespace flow
  {
    using namespace dealii;

    template <int dim>
    template <typename F>
    void
    MomentumOperator<dim>::with_degree(const F &f) const
    {
      dispatch_degree<1, 4>(matrix_free->get_dof_handler().get_fe().degree,
                            f,
                            "MomentumOperator");
    }



    template <int dim>
    void
    MomentumOperator<dim>::reinit(const Mapping<dim>              &mapping,
                                  const DoFHandler<dim>           &dof_handler,
                                  const AffineConstraints<double> &constraints,
                                  const std::vector<types::boundary_id> &sides,
                                  const std::vector<ExtraSpace> &extra_spaces)
    {
      do_nothing_sides = sides;
      typename MatrixFreeType::AdditionalData data;
      // No threads: the sums are then the same on every run.
      data.tasks_parallel_scheme = MatrixFreeType::AdditionalData::none;
      data.mapping_update_flags  = update_values | update_gradients
                                  | update_JxW_values
                                  | update_quadrature_points;
      if (!do_nothing_sides.empty())
        {
          // The face term on the boundary faces alone (a loop over them
          // beside the cells'): geometry kept per cell for every face
          // would be the largest part of the MatrixFree.
          data.mapping_update_flags_boundary_faces
            = update_values | update_gradients | update_JxW_values
              | update_normal_vectors | update_quadrature_points;
        }
      std::vector<const DoFHandler<dim> *>           dof_handlers{&dof_handler};
      std::vector<const AffineConstraints<double> *> all_constraints{
        &constraints};
      for (const auto &space : extra_spaces)
        {
          dof_handlers.push_back(space.dof_handler);
          all_constraints.push_back(space.constraints);
        }
      // A new object: an operator sharing the old one keeps it.
      matrix_free = std::make_shared<MatrixFreeType>();
      matrix_free->reinit(mapping,
                          dof_handlers,
                          all_constraints,
                          QGauss<1>(dof_handler.get_fe().degree + 1),
                          data);
      clear_coefficients();
    }



    template <int dim>
    void
    MomentumOperator<dim>::reinit(const MomentumOperator &other)
    {
      matrix_free      = other.matrix_free;
      do_nothing_sides = other.do_nothing_sides;
      clear_coefficients();
    }



    template <int dim>
    void
    MomentumOperator<dim>::clear_coefficients()
    {
      reaction.reinit(0, 0);
      viscosity.reinit(0, 0);
      rho_table.reinit(0, 0);
      boundary_face_row.clear();
      do_nothing_cell_batches.clear();
      face_viscosity.clear();
      batch_changed.clear();
      diagonal_parts.clear();
    }



    template <int dim>
    void
    MomentumOperator<dim>::copy_coefficients(const MomentumOperator &other)
    {
      AssertThrow(other.matrix_free == matrix_free,
                  ExcMessage("MomentumOperator::copy_coefficients() from an "
                             "operator on another MatrixFree."));
      const unsigned int n_batches = matrix_free->n_cell_batches();
      // As set_coefficients(): a batch keeps its diagonal part where its
      // values did not change and it has no do-nothing face.
      const bool compare = reaction.size(0) == n_batches
                           && reaction.size(1) == other.reaction.size(1);
      batch_changed.assign(n_batches, !compare);
      if (compare)
        for (unsigned int batch = 0; batch < n_batches; ++batch)
          for (unsigned int q = 0; q < reaction.size(1); ++q)
            for (unsigned int lane = 0; lane < core::VectorizedDouble::size();
                 ++lane)
              if (reaction(batch, q)[lane] != other.reaction(batch, q)[lane]
                  || viscosity(batch, q)[lane]
                       != other.viscosity(batch, q)[lane])
                batch_changed[batch] = true;
      reaction                = other.reaction;
      viscosity               = other.viscosity;
      rho_table               = other.rho_table;
      min_density             = other.min_density;
      boundary_face_row       = other.boundary_face_row;
      do_nothing_cell_batches = other.do_nothing_cell_batches;
      face_viscosity          = other.face_viscosity;
      for (const unsigned int batch : do_nothing_cell_batches)
        batch_changed[batch] = true;
    }



    template <int dim>
    void
    MomentumOperator<dim>::set_coefficients(const MaterialModel<dim> &material,
                                            const double              time,
                                            const double mass_coefficient)
    {
      constexpr unsigned int n_lanes_max = core::VectorizedDouble::size();
      // Any degree's evaluators give the points.
      FEEvaluation<dim, -1, 0, dim, double, core::VectorizedDouble> phi(
        *matrix_free);
      const unsigned int n_batches = matrix_free->n_cell_batches();
      const unsigned int n_q       = phi.n_q_points;
      // The values are compared with the ones they replace, in place: a
      // batch whose coefficients did not change keeps its diagonal part.
      const bool compare
        = reaction.size(0) == n_batches && reaction.size(1) == n_q;
      batch_changed.assign(n_batches, !compare);
      if (!compare)
        {
          reaction.reinit(n_batches, n_q);
          viscosity.reinit(n_batches, n_q);
          rho_table.reinit(n_batches, n_q);
        }
      double local_min_density = std::numeric_limits<double>::max();

      std::vector<Point<dim>> points(n_q);
      std::vector<double>     rho, mu;
      for (unsigned int batch = 0; batch < n_batches; ++batch)
        {
          phi.reinit(batch);
          const unsigned int n_lanes
            = matrix_free->n_active_entries_per_cell_batch(batch);
          for (unsigned int lane = 0; lane < n_lanes; ++lane)
            {
              for (unsigned int q = 0; q < n_q; ++q)
                for (unsigned int d = 0; d < dim; ++d)
                  points[q][d] = phi.quadrature_point(q)[d][lane];
              material.value_list(matrix_free->get_cell_iterator(batch, lane),
                                  points,
                                  time,
                                  rho,
                                  mu);
              for (unsigned int q = 0; q < n_q; ++q)
                {
                  const double r = rho[q] * mass_coefficient;
                  if (reaction(batch, q)[lane] != r
                      || viscosity(batch, q)[lane] != mu[q])
                    batch_changed[batch] = true;
                  reaction(batch, q)[lane]  = r;
                  viscosity(batch, q)[lane] = mu[q];
                  rho_table(batch, q)[lane] = rho[q];
                  local_min_density = std::min(local_min_density, rho[q]);
                }
            }
          // The empty lanes of the last batch take the first lane's values,
          // which are harmless (they are never written back).
          for (unsigned int lane = n_lanes; lane < n_lanes_max; ++lane)
            for (unsigned int q = 0; q < n_q; ++q)
              {
                reaction(batch, q)[lane]  = reaction(batch, q)[0];
                viscosity(batch, q)[lane] = viscosity(batch, q)[0];
                rho_table(batch, q)[lane] = rho_table(batch, q)[0];
              }
        }
      min_density = Utilities::MPI::min(
        local_min_density,
        matrix_free->get_dof_handler().get_communicator());

      face_viscosity.clear();
      do_nothing_cell_batches.clear();
      boundary_face_row.assign(matrix_free->n_boundary_face_batches(), -1);
      if (do_nothing_sides.empty())
        return;
      // mu at the points of the do-nothing faces, per boundary face batch
      // (all of a batch's faces have one boundary id).
      FEFaceEvaluation<dim, -1, 0, dim, double, core::VectorizedDouble>
                              face_phi(*matrix_free, true);
      const unsigned int      n_q_face = face_phi.n_q_points;
      std::vector<Point<dim>> face_points(n_q_face);
      const unsigned int      first = matrix_free->n_inner_face_batches();
      for (unsigned int b = 0; b < boundary_face_row.size(); ++b)
        {
          const unsigned int face = first + b;
          if (std::find(do_nothing_sides.begin(),
                        do_nothing_sides.end(),
                        matrix_free->get_boundary_id(face))
              == do_nothing_sides.end())
            continue;
          face_phi.reinit(face);
          AlignedVector<core::VectorizedDouble> row(n_q_face,
                                                    core::VectorizedDouble(0.));
          for (unsigned int lane = 0;
               lane < matrix_free->n_active_entries_per_face_batch(face);
               ++lane)
            {
              for (unsigned int q = 0; q < n_q_face; ++q)
                for (unsigned int d = 0; d < dim; ++d)
                  face_points[q][d] = face_phi.quadrature_point(q)[d][lane];
              material.value_list(
                matrix_free->get_face_iterator(face, lane, true).first,
                face_points,
                time,
                rho,
                mu);
              for (unsigned int q = 0; q < n_q_face; ++q)
                row[q][lane] = mu[q];
              // The cell's diagonal part holds the face's.
              const unsigned int batch
                = matrix_free->get_face_info(face).cells_interior[lane]
                  / n_lanes_max;
              batch_changed[batch] = true;
              do_nothing_cell_batches.push_back(batch);
            }
          boundary_face_row[b] = face_viscosity.size();
          face_viscosity.push_back(std::move(row));
        }
      std::sort(do_nothing_cell_batches.begin(), do_nothing_cell_batches.end());
      do_nothing_cell_batches.erase(std::unique(do_nothing_cell_batches.begin(),
                                                do_nothing_cell_batches.end()),
                                    do_nothing_cell_batches.end());
    }



    template <int dim>
    void
    MomentumOperator<dim>::initialize_dof_vector(VectorType &v) const
    {
      matrix_free->initialize_dof_vector(v);
    }



    template <int dim>
    template <int degree>
    void
    MomentumOperator<dim>::apply_points_cartesian(
      CellEvaluation<degree> &phi,
      const unsigned int      batch,
      const unsigned int      first_point) const
    {
      // On axis-aligned boxes the inverse Jacobian is diagonal and constant:
      // the quadrature work in place on the reference values and gradients
      // (stored [component][direction][point]), without the Tensor copies
      // of get_gradient() and submit_gradient(), which the compiler keeps
      // on the stack. The same arithmetic as apply_local()'s loop.
      constexpr unsigned int n_q = CellEvaluation<degree>::static_n_q_points;
      const auto             inverse_jacobian = phi.inverse_jacobian(0);
      core::VectorizedDouble scale[dim];
      for (unsigned int d = 0; d < dim; ++d)
        scale[d] = inverse_jacobian[d][d];
      core::VectorizedDouble *values    = phi.begin_values();
      core::VectorizedDouble *gradients = phi.begin_gradients();
      for (unsigned int q = first_point; q < n_q; ++q)
        {
          const core::VectorizedDouble JxW  = phi.JxW(q);
          const core::VectorizedDouble mass = reaction(batch, q) * JxW;
          const core::VectorizedDouble mu   = viscosity(batch, q) * JxW;
          for (unsigned int c = 0; c < dim; ++c)
            values[c * n_q + q] *= mass;
          for (unsigned int c = 0; c < dim; ++c)
            {
              core::VectorizedDouble &g_cc = gradients[(c * dim + c) * n_q + q];
              g_cc = (2. * mu) * (scale[c] * scale[c]) * g_cc;
              for (unsigned int d = c + 1; d < dim; ++d)
                {
                  core::VectorizedDouble &g_cd
                    = gradients[(c * dim + d) * n_q + q];
                  core::VectorizedDouble &g_dc
                    = gradients[(d * dim + c) * n_q + q];
                  const core::VectorizedDouble symmetric
                    = mu * (scale[d] * g_cd + scale[c] * g_dc);
                  g_cd = scale[d] * symmetric;
                  g_dc = scale[c] * symmetric;
                }
            }
        }
    }



    template <int dim>
    template <int degree>
    void
    MomentumOperator<dim>::apply_local(CellEvaluation<degree> &phi) const
    {
      const unsigned int batch = phi.get_current_cell_index();
      phi.evaluate(EvaluationFlags::values | EvaluationFlags::gradients);
      // On boxes all points but the first in place (the first through
      // FEEvaluation's interface, which marks the fields as submitted for
      // integrate()'s checks in Debug builds).
      const bool cartesian
        = phi.get_cell_type() == internal::MatrixFreeFunctions::cartesian;
      const unsigned int n_generic = cartesian ? 1 : phi.n_q_points;
      for (unsigned int q = 0; q < n_generic; ++q)
        {
          const auto grad_u = phi.get_gradient(q);
          phi.submit_value(reaction(batch, q) * phi.get_value(q), q);
          phi.submit_gradient(viscosity(batch, q)
                                * (grad_u + transpose(grad_u)),
                              q);
        }
      if (cartesian)
        apply_points_cartesian(phi, batch, n_generic);
      phi.integrate(EvaluationFlags::values | EvaluationFlags::gradients);
    }



    template <int dim>
    template <int degree>
    void
    MomentumOperator<dim>::apply_face_local(FaceEvaluation<degree> &phi,
                                            const int               row) const
    {
      const auto &mu = face_viscosity[row];
      phi.evaluate(EvaluationFlags::gradients);
      for (unsigned int q = 0; q < phi.n_q_points; ++q)
        phi.submit_value(
          -mu[q] * (transpose(phi.get_gradient(q)) * phi.get_normal_vector(q)),
          q);
      phi.integrate(EvaluationFlags::values);
    }



    template <int dim>
    template <int degree, bool subtract_plain>
    void
    MomentumOperator<dim>::apply_boundary_faces(
      const MatrixFreeType                        &data,
      VectorType                                  &dst,
      const VectorType                            &src,
      const std::pair<unsigned int, unsigned int> &faces) const
    {
      FaceEvaluation<degree> phi(data, true);
      const unsigned int     first = data.n_inner_face_batches();
      for (unsigned int face = faces.first; face < faces.second; ++face)
        {
          const int row = boundary_face_row[face - first];
          if (row < 0)
            continue;
          phi.reinit(face);
          if constexpr (subtract_plain)
            phi.read_dof_values_plain(src);
          else
            phi.read_dof_values(src);
          apply_face_local(phi, row);
          if constexpr (subtract_plain)
            for (unsigned int i = 0; i < phi.dofs_per_cell; ++i)
              phi.begin_dof_values()[i] = -phi.begin_dof_values()[i];
          phi.distribute_local_to_global(dst);
        }
    }



    template <int dim>
    template <int degree, bool subtract_plain>
    void
    MomentumOperator<dim>::apply(VectorType &dst, const VectorType &src) const
    {
      if (do_nothing_sides.empty())
        matrix_free->cell_loop(
          &MomentumOperator::template apply_cells<degree, subtract_plain>,
          this,
          dst,
          src,
          !subtract_plain);
      else
        matrix_free->loop(
          &MomentumOperator::template apply_cells<degree, subtract_plain>,
          &MomentumOperator::skip_inner_faces,
          &MomentumOperator::template apply_boundary_faces<degree,
                                                           subtract_plain>,
          this,
          dst,
          src,
          !subtract_plain);
    }



    template <int dim>
    template <int degree, bool subtract_plain>
    void
    MomentumOperator<dim>::apply_cells(
      const MatrixFreeType                        &data,
      VectorType                                  &dst,
      const VectorType                            &src,
      const std::pair<unsigned int, unsigned int> &batches) const
    {
      CellEvaluation<degree> phi(data);
      for (unsigned int batch = batches.first; batch < batches.second; ++batch)
        {
          phi.reinit(batch);
          if constexpr (subtract_plain)
            phi.read_dof_values_plain(src);
          else
            phi.read_dof_values(src);
          apply_local(phi);
          if constexpr (subtract_plain)
            for (unsigned int i = 0; i < phi.dofs_per_cell; ++i)
              phi.begin_dof_values()[i] = -phi.begin_dof_values()[i];
          phi.distribute_local_to_global(dst);
        }
    }



    template <int dim>
    void
    MomentumOperator<dim>::vmult(VectorType &dst, const VectorType &src) const
    {
      Assert(reaction.size(0) == matrix_free->n_cell_batches(),
             ExcMessage(
               "MomentumOperator::vmult() before set_coefficients()."));
      with_degree([&](auto degree) {
        apply<decltype(degree)::value, false>(dst, src);
      });
      for (const unsigned int i : matrix_free->get_constrained_dofs())
        dst.local_element(i) = src.local_element(i);
    }



    template <int dim>
    void
    MomentumOperator<dim>::subtract_plain(const VectorType &u,
                                          VectorType       &dst) const
    {
      Assert(reaction.size(0) == matrix_free->n_cell_batches(),
             ExcMessage("MomentumOperator::subtract_plain() before "
                        "set_coefficients()."));
      with_degree([&](auto degree) {
        apply<decltype(degree)::value, true>(dst, u);
      });
    }



    template <int dim>
    void
    MomentumOperator<dim>::for_each_cell_matrix(
      const std::function<void(const unsigned int,
                               const FullMatrix<double> &,
                               const std::vector<types::global_dof_index> &)>
                                                    &cell_matrix,
      const std::function<bool(const unsigned int)> &selected) const
    {
      // Column by column: the kernel applied to unit vectors. deal.II 9.4's
      // MatrixFreeTools::compute_diagonal() corrupts the heap for this
      // vector-valued element, so the constraints are applied here.
      const unsigned int n
        = matrix_free->get_dof_handler().get_fe().n_dofs_per_cell();
      // FEEvaluation's dof j is the element's dof numbering[j].
      const std::vector<unsigned int> &numbering
        = matrix_free->get_shape_info().lexicographic_numbering;
      AssertDimension(numbering.size(), n);
      constexpr unsigned int n_lanes_max = core::VectorizedDouble::size();
      std::vector<FullMatrix<double>>      matrices(n_lanes_max,
                                               FullMatrix<double>(n, n));
      std::vector<types::global_dof_index> indices(n);
      with_degree([&](auto degree) {
        // The do-nothing faces' matrices first, each added to its cell's
        // (FEFaceEvaluation's dofs are the cell's, numbered as
        // FEEvaluation's).
        std::map<unsigned int, FullMatrix<double>> face_matrices;
        if (!face_viscosity.empty())
          {
            FaceEvaluation<decltype(degree)::value> face_phi(*matrix_free,
                                                             true);
            const unsigned int first = matrix_free->n_inner_face_batches();
            for (unsigned int b = 0; b < boundary_face_row.size(); ++b)
              {
                if (boundary_face_row[b] < 0)
                  continue;
                const unsigned int face = first + b;
                face_phi.reinit(face);
                const auto &info = matrix_free->get_face_info(face);
                for (unsigned int j = 0; j < n; ++j)
                  {
                    for (unsigned int i = 0; i < n; ++i)
                      face_phi.begin_dof_values()[i] = i == j ? 1. : 0.;
                    apply_face_local(face_phi, boundary_face_row[b]);
                    for (unsigned int lane = 0;
                         lane
                         < matrix_free->n_active_entries_per_face_batch(face);
                         ++lane)
                      {
                        auto &matrix = face_matrices[info.cells_interior[lane]];
                        if (matrix.m() == 0)
                          matrix.reinit(n, n);
                        for (unsigned int i = 0; i < n; ++i)
                          matrix(numbering[i], numbering[j])
                            += face_phi.begin_dof_values()[i][lane];
                      }
                  }
              }
          }
        CellEvaluation<decltype(degree)::value> phi(*matrix_free);
        for (unsigned int batch = 0; batch < matrix_free->n_cell_batches();
             ++batch)
          {
            if (selected && !selected(batch))
              continue;
            phi.reinit(batch);
            for (unsigned int j = 0; j < n; ++j)
              {
                for (unsigned int i = 0; i < n; ++i)
                  phi.begin_dof_values()[i] = i == j ? 1. : 0.;
                apply_local(phi);
                for (unsigned int lane = 0; lane < n_lanes_max; ++lane)
                  for (unsigned int i = 0; i < n; ++i)
                    matrices[lane](numbering[i], numbering[j])
                      = phi.begin_dof_values()[i][lane];
              }
            for (unsigned int lane = 0;
                 lane < matrix_free->n_active_entries_per_cell_batch(batch);
                 ++lane)
              {
                const auto face_matrix
                  = face_matrices.find(batch * n_lanes_max + lane);
                if (face_matrix != face_matrices.end())
                  matrices[lane].add(1., face_matrix->second);
                matrix_free->get_cell_iterator(batch, lane)
                  ->get_dof_indices(indices);
                cell_matrix(batch * n_lanes_max + lane,
                            matrices[lane],
                            indices);
              }
          }
      });
    }



    template <int dim>
    void
    MomentumOperator<dim>::compute_diagonal(
      const AffineConstraints<double> &constraints,
      VectorType                      &diagonal) const
    {
      // Entry j of C^T A C: the sum over the cell dofs i, k that depend on j
      // (with weights w_i, w_k) of w_i w_k A_ik.
      std::vector<std::tuple<types::global_dof_index, unsigned int, double>>
                             dependencies;
      constexpr unsigned int n_lanes_max = core::VectorizedDouble::size();
      const bool             reuse
        = diagonal_parts.size() == matrix_free->n_cell_batches() * n_lanes_max;
      if (!reuse)
        diagonal_parts.assign(matrix_free->n_cell_batches() * n_lanes_max, {});
      const auto changed = [&](const unsigned int batch) {
        return !reuse || batch_changed[batch];
      };
      for_each_cell_matrix(
        [&](const unsigned int                          cell,
            const FullMatrix<double>                   &A,
            const std::vector<types::global_dof_index> &indices) {
          dependencies.clear();
          diagonal_parts[cell].clear();
          for (unsigned int i = 0; i < indices.size(); ++i)
            if (const auto *entries
                = constraints.get_constraint_entries(indices[i]))
              for (const auto &[j, w] : *entries)
                dependencies.emplace_back(j, i, w);
            else if (!constraints.is_constrained(indices[i]))
              dependencies.emplace_back(indices[i], i, 1.);
          std::sort(dependencies.begin(), dependencies.end());
          for (std::size_t a = 0; a < dependencies.size();)
            {
              std::size_t b   = a;
              double      sum = 0.;
              for (; b < dependencies.size()
                     && std::get<0>(dependencies[b])
                          == std::get<0>(dependencies[a]);
                   ++b)
                for (std::size_t c = a; c < dependencies.size()
                                        && std::get<0>(dependencies[c])
                                             == std::get<0>(dependencies[a]);
                     ++c)
                  sum += std::get<2>(dependencies[b])
                         * std::get<2>(dependencies[c])
                         * A(std::get<1>(dependencies[b]),
                             std::get<1>(dependencies[c]));
              diagonal_parts[cell].emplace_back(std::get<0>(dependencies[a]),
                                                sum);
              a = b;
            }
        },
        changed);
      matrix_free->initialize_dof_vector(diagonal);
      for (const auto &part : diagonal_parts)
        for (const auto &[j, value] : part)
          diagonal(j) += value;
      diagonal.compress(VectorOperation::add);
      for (const unsigned int i : matrix_free->get_constrained_dofs())
        diagonal.local_element(i) = 1.;
    }



    template <int dim>
    void
    MomentumOperator<dim>::compute_matrix(
      const AffineConstraints<double> &constraints,
      TrilinosWrappers::SparseMatrix  &matrix) const
    {
      matrix = 0.;
      for_each_cell_matrix(
        [&](const unsigned int,
            const FullMatrix<double>                   &A,
            const std::vector<types::global_dof_index> &indices) {
          constraints.distribute_local_to_global(A, indices, matrix);
        });
      matrix.compress(VectorOperation::add);
    }

    template class MomentumOperator<2>;
    template class MomentumOperator<3>;
  } // namespace flow
} // namespace cellfront
