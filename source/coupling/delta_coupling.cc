#include <cellfront/coupling/delta_coupling.h>
#include <cellfront/coupling/marker_bins.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <memory>

namespace cellfront
{
  namespace coupling
  {
    using namespace dealii;

    namespace
    {
      template <int dim>
      std::pair<Point<dim>, Point<dim>>
      cell_box(const typename DoFHandler<dim>::active_cell_iterator &cell,
               const double                                          margin)
      {
        Point<dim> lo = cell->vertex(0), hi = cell->vertex(0);
        for (const unsigned int v : cell->vertex_indices())
          for (unsigned int d = 0; d < dim; ++d)
            {
              lo[d] = std::min(lo[d], cell->vertex(v)[d]);
              hi[d] = std::max(hi[d], cell->vertex(v)[d]);
            }
        for (unsigned int d = 0; d < dim; ++d)
          {
            lo[d] -= margin;
            hi[d] += margin;
          }
        return {lo, hi};
      }
    } // namespace



    template <int dim>
    DeltaCoupling<dim>::DeltaCoupling(const DoFHandler<dim> &velocity_dofs,
                                      const Method           method,
                                      const double           kernel_width,
                                      const unsigned int     quadrature_points,
                                      std::shared_ptr<const DeltaKernel> kernel)
      : dofs(velocity_dofs)
      , method(method)
      , h(kernel_width)
      , delta_kernel(std::move(kernel))
      , n_quadrature(quadrature_points)
    {
      AssertThrow(delta_kernel != nullptr,
                  ExcMessage("No delta kernel given."));
      AssertThrow(h > 0, ExcMessage("The kernel width must be positive."));
    }



    template <int dim>
    DeltaCoupling<dim>::DeltaCoupling(const DoFHandler<dim> &velocity_dofs,
                                      const Method           method,
                                      const double           kernel_width,
                                      const unsigned int     quadrature_points)
      : DeltaCoupling(velocity_dofs,
                      method,
                      kernel_width,
                      quadrature_points,
                      create_delta_kernel(delta_kernels().default_name()))
    {}



    template <int dim>
    void
    DeltaCoupling<dim>::reinit(const std::vector<Point<dim>> &markers)
    {
      n_markers = markers.size();
      entries.clear();
      if (method == Method::regularized_delta)
        reinit_regularized(markers);
      else
        reinit_point_evaluation(markers);
    }



    template <int dim>
    void
    DeltaCoupling<dim>::reinit_regularized(const std::vector<Point<dim>> &X)
    {
      const double          radius = support_radius();
      const MarkerBins<dim> bins(X, radius);
      // A cell's Gauss rule: n_quadrature points per direction, or
      // finer_points in the cells finer than the band (entry_quadrature()).
      // QGauss<dim> is the tensor product of QGauss<1>, the first
      // coordinate fastest: point q has index grid_index[c][q] along c, and
      // the point with index i along c and 0 along the others is
      // grid_point[c][i].
      struct Rule
      {
        Rule(const FiniteElement<dim> &fe, const unsigned int n)
          : n(n)
          , quadrature_1d(n)
          , quadrature(n)
          , fe_values(fe,
                      quadrature,
                      update_quadrature_points | update_JxW_values)
        {
          for (unsigned int c = 0, step = 1; c < dim; ++c, step *= n)
            {
              for (unsigned int i = 0; i < n; ++i)
                grid_point[c].push_back(i * step);
              for (unsigned int q = 0; q < quadrature.size(); ++q)
                grid_index[c].push_back((q / step) % n);
            }
        }
        const unsigned int                         n;
        const QGauss<1>                            quadrature_1d;
        const QGauss<dim>                          quadrature;
        FEValues<dim>                              fe_values;
        std::array<std::vector<unsigned int>, dim> grid_index, grid_point;
      };
      std::vector<std::unique_ptr<Rule>> rules;
      const auto rule_of = [&](const unsigned int n) -> Rule & {
        for (const auto &r : rules)
          if (r->n == n)
            return *r;
        rules.push_back(std::make_unique<Rule>(dofs.get_fe(), n));
        return *rules.back();
      };

      // Moments of the raw weights per marker: sum w, sum w d, sum w d d^T,
      // d = x_q - X.
      const unsigned int  stride = 1 + dim + dim * dim;
      std::vector<double> moments(n_markers * stride, 0.);
      // Each entry's quadrature points, for the offsets of the correction.
      std::vector<std::vector<Point<dim>>> entry_points;

      // The raw weights and their moments. The kernel is evaluated in
      // batches (DeltaKernel::values()): one virtual call per marker and
      // direction, not per evaluation.
      const DeltaKernel        &kernel = *delta_kernel;
      std::vector<unsigned int> candidates;
      // Off the grid: every coordinate of every point and its 1D kernel.
      std::vector<double> point_offsets, point_kernel;
      // On a grid cell: per direction the 1D Gauss weight times the 1D
      // kernel at each coordinate, and the offsets d_c of those coordinates.
      std::array<std::vector<double>, dim> weighted_1d, offset_1d;
      std::vector<double>                  raw;
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const auto box = cell_box<dim>(cell, radius);
            candidates.clear();
            bins.for_each_near(box.first,
                               box.second,
                               [&](const unsigned int m) {
                                 bool inside = true;
                                 for (unsigned int d = 0; d < dim; ++d)
                                   inside = inside && X[m][d] > box.first[d]
                                            && X[m][d] < box.second[d];
                                 if (inside)
                                   candidates.push_back(m);
                               });
            if (candidates.empty())
              continue;

            Rule              &rule       = rule_of(entry_quadrature(cell));
            const unsigned int n_1d       = rule.n;
            const auto        &quadrature = rule.quadrature;
            const auto        &grid_index = rule.grid_index;
            const auto        &grid_point = rule.grid_point;
            FEValues<dim>     &fe_values  = rule.fe_values;
            fe_values.reinit(cell);
            for (unsigned int c = 0; c < dim; ++c)
              {
                weighted_1d[c].resize(n_1d);
                offset_1d[c].resize(n_1d);
              }
            raw.resize(quadrature.size());
            CellEntry entry;
            entry.cell      = cell;
            entry.points_1d = n_1d;
            // At most one contribution (a row of n_q weights) per
            // candidate: one allocation per list instead of one per
            // doubling.
            entry.marker.reserve(candidates.size());
            entry.weight.reserve(candidates.size() * quadrature.size());
            // On an axis-parallel box the Gauss points form a grid and JxW
            // is det J times the product of the 1D weights: the
            // tensor-product kernel needs the 1D kernel at n coordinates per
            // direction only (dim n instead of dim n^dim evaluations per
            // marker), and the moments are products of 1D sums. The same
            // values to round-off.
            const double tolerance = 1e-12 * cell->diameter();
            const double det_J     = fe_values.JxW(0) / quadrature.weight(0);
            bool         on_grid   = true;
            for (unsigned int q = 0; q < quadrature.size() && on_grid; ++q)
              {
                on_grid
                  = std::abs(fe_values.JxW(q) / quadrature.weight(q) - det_J)
                    <= 1e-12 * std::abs(det_J);
                for (unsigned int c = 0; c < dim && on_grid; ++c)
                  on_grid = std::abs(fe_values.quadrature_point(q)[c]
                                     - fe_values.quadrature_point(
                                       grid_point[c][grid_index[c][q]])[c])
                            <= tolerance;
              }
            for (const unsigned int m : candidates)
              {
                double *M = &moments[m * stride];
                if (on_grid)
                  {
                    // Per direction: S0 = sum a, S1 = sum a d, S2 = sum a d^2
                    // over the 1D coordinates, a the weighted 1D kernel.
                    std::array<double, dim> S0, S1, S2;
                    for (unsigned int c = 0; c < dim; ++c)
                      {
                        for (unsigned int i = 0; i < n_1d; ++i)
                          offset_1d[c][i]
                            = fe_values.quadrature_point(grid_point[c][i])[c]
                              - X[m][c];
                        kernel.values(offset_1d[c].data(),
                                      n_1d,
                                      h,
                                      weighted_1d[c].data());
                        S0[c] = S1[c] = S2[c] = 0.;
                        for (unsigned int i = 0; i < n_1d; ++i)
                          {
                            const double a = weighted_1d[c][i]
                              *= rule.quadrature_1d.weight(i);
                            const double d = offset_1d[c][i];
                            S0[c] += a;
                            S1[c] += a * d;
                            S2[c] += a * d * d;
                          }
                      }
                    // The product of S0 over the directions other than
                    // those given (b = a for one only).
                    const auto others
                      = [&](const unsigned int a, const unsigned int b) {
                          double product = det_J;
                          for (unsigned int c = 0; c < dim; ++c)
                            if (c != a && c != b)
                              product *= S0[c];
                          return product;
                        };
                    M[0] += others(dim, dim);
                    for (unsigned int a = 0; a < dim; ++a)
                      {
                        M[1 + a] += S1[a] * others(a, a);
                        for (unsigned int b = 0; b < dim; ++b)
                          M[1 + dim + a * dim + b]
                            += a == b ? S2[a] * others(a, a) :
                                        S1[a] * S1[b] * others(a, b);
                      }
                    for (unsigned int q = 0; q < quadrature.size(); ++q)
                      {
                        double w = det_J;
                        for (unsigned int c = 0; c < dim; ++c)
                          w *= weighted_1d[c][grid_index[c][q]];
                        raw[q] = w;
                      }
                  }
                else
                  {
                    // Every coordinate of every point: point q, direction
                    // c at q dim + c.
                    point_offsets.resize(quadrature.size() * dim);
                    point_kernel.resize(point_offsets.size());
                    for (unsigned int q = 0; q < quadrature.size(); ++q)
                      for (unsigned int c = 0; c < dim; ++c)
                        point_offsets[q * dim + c]
                          = fe_values.quadrature_point(q)[c] - X[m][c];
                    kernel.values(point_offsets.data(),
                                  point_offsets.size(),
                                  h,
                                  point_kernel.data());
                    for (unsigned int q = 0; q < quadrature.size(); ++q)
                      {
                        // w = D(d) JxW, D the tensor product of the 1D
                        // kernel.
                        const Tensor<1, dim> d
                          = fe_values.quadrature_point(q) - X[m];
                        double w = fe_values.JxW(q);
                        for (unsigned int c = 0; c < dim; ++c)
                          w *= point_kernel[q * dim + c];
                        raw[q] = w;
                        M[0] += w;
                        for (unsigned int a = 0; a < dim; ++a)
                          {
                            M[1 + a] += w * d[a];
                            for (unsigned int b = 0; b < dim; ++b)
                              M[1 + dim + a * dim + b] += w * d[a] * d[b];
                          }
                      }
                  }
                if (std::any_of(raw.begin(), raw.end(), [](const double w) {
                      return w != 0.;
                    }))
                  {
                    entry.marker.push_back(m);
                    entry.weight.insert(entry.weight.end(),
                                        raw.begin(),
                                        raw.end());
                  }
              }
            if (!entry.marker.empty())
              {
                entries.push_back(std::move(entry));
                entry_points.push_back(fe_values.get_quadrature_points());
              }
          }

      Utilities::MPI::sum(moments, dofs.get_communicator(), moments);

      // Corrected weights w (c0 + c.d) with sum = 1 and first moments 0:
      // [M0 M1^T; M1 M2] [c0; c] = [1; 0].
      std::vector<double> correction(n_markers * (1 + dim), 0.);
      FullMatrix<double>  A(1 + dim, 1 + dim), A_inverse(1 + dim, 1 + dim);
      for (unsigned int m = 0; m < n_markers; ++m)
        {
          const double *M = &moments[m * stride];
          AssertThrow(M[0] > 0,
                      ExcMessage("A front marker lies outside the mesh (its "
                                 "kernel covers no quadrature point)."));
          A(0, 0) = M[0];
          for (unsigned int a = 0; a < dim; ++a)
            {
              A(0, 1 + a) = A(1 + a, 0) = M[1 + a];
              for (unsigned int b = 0; b < dim; ++b)
                A(1 + a, 1 + b) = M[1 + dim + a * dim + b];
            }
          A_inverse.invert(A);
          for (unsigned int r = 0; r < 1 + dim; ++r)
            correction[m * (1 + dim) + r] = A_inverse(r, 0);
        }
      for (unsigned int e = 0; e < entries.size(); ++e)
        for (unsigned int k = 0; k < entries[e].marker.size(); ++k)
          {
            const unsigned int n_q = points_per_contribution(entries[e]);
            const unsigned int m   = entries[e].marker[k];
            const double      *c   = &correction[m * (1 + dim)];
            double            *w   = &entries[e].weight[k * n_q];
            for (unsigned int q = 0; q < n_q; ++q)
              {
                const Point<dim> &x = entry_points[e][q];
                double            f = c[0];
                for (unsigned int a = 0; a < dim; ++a)
                  f += c[1 + a] * (x[a] - X[m][a]);
                w[q] *= f;
              }
          }
    }



    template <int dim>
    void
    DeltaCoupling<dim>::reinit_point_evaluation(
      const std::vector<Point<dim>> &X)
    {
      const double          tolerance = 1e-10;
      const MarkerBins<dim> bins(X, support_radius());
      const MappingQ1<dim>  mapping;
      std::vector<double>   count(n_markers, 0.);

      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const auto box = cell_box<dim>(cell, tolerance * cell->diameter());
            CellEntry  entry;
            entry.cell = cell;
            bins
              .for_each_near(box.first, box.second, [&](const unsigned int m) {
                for (unsigned int d = 0; d < dim; ++d)
                  if (X[m][d] < box.first[d] || X[m][d] > box.second[d])
                    return;
                const Point<dim> unit
                  = mapping.transform_real_to_unit_cell(cell, X[m]);
                if (!GeometryInfo<dim>::is_inside_unit_cell(unit, tolerance))
                  return;
                entry.marker.push_back(m);
                entry.weight.push_back(1.);
                entry.unit_points.push_back(
                  GeometryInfo<dim>::project_to_unit_cell(unit));
                count[m] += 1.;
              });
            if (!entry.marker.empty())
              entries.push_back(std::move(entry));
          }

      // A marker on a face or vertex lies in several cells: share it.
      Utilities::MPI::sum(count, dofs.get_communicator(), count);
      for (unsigned int m = 0; m < n_markers; ++m)
        AssertThrow(count[m] > 0,
                    ExcMessage("A front marker lies outside the mesh."));
      for (auto &entry : entries)
        for (unsigned int k = 0; k < entry.marker.size(); ++k)
          entry.weight[k] /= count[entry.marker[k]];
    }



    template <int dim>
    template <typename Body>
    void
    DeltaCoupling<dim>::for_each_entry(const UpdateFlags flags, Body body) const
    {
      const auto &fe = dofs.get_fe();
      // Regularized delta: one FEValues per Gauss rule in use.
      std::vector<std::unique_ptr<FEValues<dim>>> rules;
      for (const auto &entry : entries)
        {
          FEValues<dim> *fe_values = nullptr;
          if (method == Method::point_evaluation)
            {
              rules.clear();
              rules.push_back(std::make_unique<FEValues<dim>>(
                fe,
                Quadrature<dim>(entry.unit_points),
                flags));
              fe_values = rules[0].get();
            }
          else
            {
              const unsigned int n_q = points_per_contribution(entry);
              for (const auto &r : rules)
                if (r->n_quadrature_points == n_q)
                  fe_values = r.get();
              if (!fe_values)
                {
                  rules.push_back(std::make_unique<FEValues<dim>>(
                    fe,
                    QGauss<dim>(entry.points_1d),
                    flags));
                  fe_values = rules.back().get();
                }
            }
          fe_values->reinit(entry.cell);
          body(entry, *fe_values);
        }
    }



    template <int dim>
    unsigned int
    DeltaCoupling<dim>::points_per_contribution(const CellEntry &entry) const
    {
      return method == Method::regularized_delta ?
               Utilities::pow(entry.points_1d, dim) :
               1;
    }



    template <int dim>
    void
    DeltaCoupling<dim>::set_finer_cell_quadrature(const double       cell_size,
                                                  const unsigned int points)
    {
      AssertThrow(points <= 10,
                  ExcMessage("Gauss points per direction: at most 10."));
      finer_than   = cell_size;
      finer_points = points;
    }



    template <int dim>
    unsigned int
    DeltaCoupling<dim>::entry_quadrature(
      const typename DoFHandler<dim>::active_cell_iterator &cell) const
    {
      // A cell of half the given size or less (its diameter against the
      // given size's cube's, with room for round-off).
      const double cube_diameter = finer_than * std::sqrt(double(dim));
      return finer_points > 0 && cell->diameter() < 0.75 * cube_diameter ?
               finer_points :
               n_quadrature;
    }



    template <int dim>
    template <unsigned int values_per_marker, typename AtPoints>
    std::vector<double>
    DeltaCoupling<dim>::sum_over_contributions(const VectorType &vector,
                                               const UpdateFlags flags,
                                               AtPoints at_points) const
    {
      // The field at each evaluation point of a cell once, then its weighted
      // sum per contribution: n_points x n_dofs + contributions x values
      // operations per cell instead of contributions x n_dofs (a 3D cell near
      // the membrane carries thousands of contributions).
      std::vector<double> sums(n_markers * values_per_marker, 0.);
      Vector<double>      local(dofs.get_fe().n_dofs_per_cell());
      std::vector<double> at;
      for_each_entry(
        flags,
        [&](const CellEntry &entry, const FEValues<dim> &fe_values) {
          const unsigned int n_weights = points_per_contribution(entry);
          entry.cell->get_dof_values(vector, local);
          at.assign(fe_values.n_quadrature_points * values_per_marker, 0.);
          at_points(fe_values, local, at.data());
          for (unsigned int k = 0; k < entry.marker.size(); ++k)
            {
              const double *w = &entry.weight[k * n_weights];
              const double *a = &at[first_point_of(k) * values_per_marker];
              // In registers: stored sums might alias the weights.
              std::array<double, values_per_marker> sum{};
              for (unsigned int j = 0; j < n_weights; ++j)
                for (unsigned int v = 0; v < values_per_marker; ++v)
                  sum[v] += w[j] * a[j * values_per_marker + v];
              for (unsigned int v = 0; v < values_per_marker; ++v)
                sums[entry.marker[k] * values_per_marker + v] += sum[v];
            }
        });
      Utilities::MPI::sum(sums, dofs.get_communicator(), sums);
      return sums;
    }



    template <int dim>
    void
    DeltaCoupling<dim>::interpolate(const VectorType            &velocity,
                                    std::vector<Tensor<1, dim>> &U) const
    {
      const auto               &fe   = dofs.get_fe();
      const std::vector<double> sums = sum_over_contributions<dim>(
        velocity,
        update_values,
        [&](const FEValues<dim>  &fe_values,
            const Vector<double> &local,
            double               *at) {
          for (unsigned int q = 0; q < fe_values.n_quadrature_points; ++q)
            for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
              at[q * dim + fe.system_to_component_index(i).first]
                += local(i) * fe_values.shape_value(i, q);
        });
      U.resize(n_markers);
      for (unsigned int m = 0; m < n_markers; ++m)
        for (unsigned int d = 0; d < dim; ++d)
          U[m][d] = sums[m * dim + d];
    }



    template <int dim>
    void
    DeltaCoupling<dim>::interpolate_gradient(
      const VectorType            &velocity,
      std::vector<Tensor<2, dim>> &G) const
    {
      const auto               &fe   = dofs.get_fe();
      const std::vector<double> sums = sum_over_contributions<dim * dim>(
        velocity,
        update_gradients,
        [&](const FEValues<dim>  &fe_values,
            const Vector<double> &local,
            double               *at) {
          for (unsigned int q = 0; q < fe_values.n_quadrature_points; ++q)
            for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
              {
                const unsigned int   c = fe.system_to_component_index(i).first;
                const Tensor<1, dim> g = fe_values.shape_grad(i, q);
                for (unsigned int d = 0; d < dim; ++d)
                  at[(q * dim + c) * dim + d] += local(i) * g[d];
              }
        });
      G.resize(n_markers);
      for (unsigned int m = 0; m < n_markers; ++m)
        for (unsigned int c = 0; c < dim; ++c)
          for (unsigned int d = 0; d < dim; ++d)
            G[m][c][d] = sums[(m * dim + c) * dim + d];
    }



    template <int dim>
    template <typename Test>
    void
    DeltaCoupling<dim>::spread_vectors(
      const std::vector<Tensor<1, dim>> &vectors,
      const UpdateFlags                  flags,
      const AffineConstraints<double>   &constraints,
      VectorType                        &rhs,
      Test                               test) const
    {
      // As sum_over_contributions, the other way round: the weighted vectors
      // summed per evaluation point first, then tested once per point.
      AssertDimension(vectors.size(), n_markers);
      const auto                          &fe = dofs.get_fe();
      Vector<double>                       cell_rhs(fe.n_dofs_per_cell());
      std::vector<types::global_dof_index> indices(fe.n_dofs_per_cell());
      std::vector<Tensor<1, dim>>          at;
      for_each_entry(
        flags,
        [&](const CellEntry &entry, const FEValues<dim> &fe_values) {
          const unsigned int n_weights = points_per_contribution(entry);
          at.assign(fe_values.n_quadrature_points, Tensor<1, dim>());
          for (unsigned int k = 0; k < entry.marker.size(); ++k)
            {
              const Tensor<1, dim> &v = vectors[entry.marker[k]];
              const double         *w = &entry.weight[k * n_weights];
              Tensor<1, dim>       *a = &at[first_point_of(k)];
              for (unsigned int j = 0; j < n_weights; ++j)
                a[j] += w[j] * v;
            }
          cell_rhs = 0;
          for (unsigned int q = 0; q < at.size(); ++q)
            for (unsigned int i = 0; i < fe.n_dofs_per_cell(); ++i)
              cell_rhs(i) += test(fe_values, at[q], i, q);
          entry.cell->get_dof_indices(indices);
          constraints.distribute_local_to_global(cell_rhs, indices, rhs);
        });
    }



    template <int dim>
    void
    DeltaCoupling<dim>::spread(const std::vector<Tensor<1, dim>> &F,
                               const AffineConstraints<double>   &constraints,
                               VectorType                        &rhs) const
    {
      const auto &fe = dofs.get_fe();
      spread_vectors(F,
                     update_values,
                     constraints,
                     rhs,
                     [&](const FEValues<dim>  &fe_values,
                         const Tensor<1, dim> &f,
                         const unsigned int    i,
                         const unsigned int    q) {
                       return f[fe.system_to_component_index(i).first]
                              * fe_values.shape_value(i, q);
                     });
    }



    template <int dim>
    void
    DeltaCoupling<dim>::spread_gradient(
      const std::vector<Tensor<1, dim>> &G,
      const AffineConstraints<double>   &constraints,
      VectorType                        &rhs) const
    {
      Assert(method == Method::regularized_delta, ExcNotImplemented());
      spread_vectors(G,
                     update_gradients,
                     constraints,
                     rhs,
                     [](const FEValues<dim>  &fe_values,
                        const Tensor<1, dim> &g,
                        const unsigned int    i,
                        const unsigned int    q) {
                       return g * fe_values.shape_grad(i, q);
                     });
    }

    template class DeltaCoupling<2>;
    template class DeltaCoupling<3>;
  } // namespace coupling
} // namespace cellfront
