#include <cellfront/coupling/delta_coupling.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/vector.h>

#include <deal.II/fe/fe_values.h>
#include <deal.II/fe/mapping_q1.h>

#include <array>
#include <cmath>
#include <unordered_map>

namespace cellfront
{
  namespace coupling
  {
    using namespace dealii;

    namespace
    {
      /// Markers sorted into square (cubic) bins of a given size, to find
      /// the markers near a cell without looking at all of them.
      template <int dim>
      class MarkerBins
      {
      public:
        MarkerBins(const std::vector<Point<dim>> &markers, const double size)
          : size(size)
        {
          for (unsigned int m = 0; m < markers.size(); ++m)
            {
              Key k;
              for (unsigned int d = 0; d < dim; ++d)
                {
                  k[d]       = bin(markers[m][d]);
                  lowest[d]  = m == 0 ? k[d] : std::min(lowest[d], k[d]);
                  highest[d] = m == 0 ? k[d] : std::max(highest[d], k[d]);
                }
              bins[k].push_back(m);
            }
        }

        /// Markers in the bins that overlap [lo, hi].
        template <typename F>
        void
        for_each_near(const Point<dim> &lo, const Point<dim> &hi, F f) const
        {
          // Only the range of occupied bins: a coarse cell far from the
          // fronts would otherwise look up every empty bin of its box.
          if (bins.empty())
            return;
          Key first, last;
          for (unsigned int d = 0; d < dim; ++d)
            {
              first[d] = std::max(bin(lo[d]), lowest[d]);
              last[d]  = std::min(bin(hi[d]), highest[d]);
              if (first[d] > last[d])
                return;
            }
          // All bins first <= k <= last, the first coordinate fastest.
          Key k = first;
          while (true)
            {
              const auto it = bins.find(k);
              if (it != bins.end())
                for (const unsigned int m : it->second)
                  f(m);
              unsigned int d = 0;
              for (; d < dim; ++d)
                if (k[d] < last[d])
                  {
                    ++k[d];
                    break;
                  }
                else
                  k[d] = first[d];
              if (d == dim)
                return;
            }
        }

      private:
        using Key = std::array<long, dim>;
        struct Hash
        {
          std::size_t
          operator()(const Key &k) const
          {
            std::size_t hash = 0;
            for (const long i : k)
              hash = hash * 1000003u ^ std::hash<long>()(i);
            return hash;
          }
        };

        long
        bin(const double x) const
        {
          return static_cast<long>(std::floor(x / size));
        }
        double                                                   size;
        std::unordered_map<Key, std::vector<unsigned int>, Hash> bins;
        /// The smallest and largest occupied bin in each direction.
        Key lowest{}, highest{};
      };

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
      const QGauss<dim>     quadrature(n_quadrature);
      FEValues<dim>         fe_values(dofs.get_fe(),
                              quadrature,
                              update_quadrature_points | update_JxW_values);

      // Moments of the raw weights per marker: sum w, sum w d, sum w d d^T,
      // d = x_q - X.
      const unsigned int                       stride = 1 + dim + dim * dim;
      std::vector<double>                      moments(n_markers * stride, 0.);
      std::vector<std::vector<Tensor<1, dim>>> offsets;

      // QGauss<dim> is the tensor product of QGauss<1>, the first
      // coordinate fastest: point q has index grid_index[c][q] along c; the
      // point with index i along c and 0 along the others is
      // grid_point[c][i], and grid_corner[c][q] =
      // grid_point[c][grid_index[c][q]] is where point q's coordinate c is read
      // on a grid.
      std::array<std::vector<unsigned int>, dim> grid_index, grid_point,
        grid_corner;
      std::array<std::vector<double>, dim> kernel_1d;
      for (unsigned int c = 0, step = 1; c < dim; ++c, step *= n_quadrature)
        {
          kernel_1d[c].resize(n_quadrature);
          for (unsigned int i = 0; i < n_quadrature; ++i)
            grid_point[c].push_back(i * step);
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              grid_index[c].push_back((q / step) % n_quadrature);
              grid_corner[c].push_back(grid_point[c][grid_index[c].back()]);
            }
        }

      // The raw weights and their moments. The kernel is evaluated in
      // batches (DeltaKernel::values()): one virtual call per marker and
      // direction, not per evaluation.
      const DeltaKernel        &kernel = *delta_kernel;
      std::vector<unsigned int> candidates;
      std::vector<double>       offsets_1d, kernel_values;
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

            fe_values.reinit(cell);
            CellEntry                   entry;
            std::vector<Tensor<1, dim>> entry_offsets;
            entry.cell = cell;
            // At most one contribution per candidate and point: one
            // allocation per list instead of one per doubling.
            const std::size_t most = candidates.size() * quadrature.size();
            entry.marker.reserve(most);
            entry.weight.reserve(most);
            entry.q_index.reserve(most);
            entry_offsets.reserve(most);
            // On an axis-parallel cell the Gauss points form a grid, and
            // the tensor-product kernel needs the 1D kernel at its n
            // coordinates per direction only: dim n instead of dim n^dim
            // evaluations per marker (the same values to round-off).
            bool         on_grid   = true;
            const double tolerance = 1e-12 * cell->diameter();
            for (unsigned int q = 0; q < quadrature.size() && on_grid; ++q)
              for (unsigned int c = 0; c < dim && on_grid; ++c)
                on_grid
                  = std::abs(fe_values.quadrature_point(q)[c]
                             - fe_values.quadrature_point(grid_corner[c][q])[c])
                    <= tolerance;
            for (const unsigned int m : candidates)
              {
                if (on_grid)
                  for (unsigned int c = 0; c < dim; ++c)
                    {
                      offsets_1d.resize(n_quadrature);
                      for (unsigned int i = 0; i < n_quadrature; ++i)
                        offsets_1d[i]
                          = fe_values.quadrature_point(grid_point[c][i])[c]
                            - X[m][c];
                      kernel.values(offsets_1d.data(),
                                    n_quadrature,
                                    h,
                                    kernel_1d[c].data());
                    }
                else
                  {
                    // Every coordinate of every point: point q, direction
                    // c at q dim + c.
                    offsets_1d.resize(quadrature.size() * dim);
                    kernel_values.resize(offsets_1d.size());
                    for (unsigned int q = 0; q < quadrature.size(); ++q)
                      for (unsigned int c = 0; c < dim; ++c)
                        offsets_1d[q * dim + c]
                          = fe_values.quadrature_point(q)[c] - X[m][c];
                    kernel.values(offsets_1d.data(),
                                  offsets_1d.size(),
                                  h,
                                  kernel_values.data());
                  }
                for (unsigned int q = 0; q < quadrature.size(); ++q)
                  {
                    // w = D(d) JxW, D the tensor product of the 1D kernel.
                    const Tensor<1, dim> d
                      = fe_values.quadrature_point(q) - X[m];
                    double w = fe_values.JxW(q);
                    for (unsigned int c = 0; c < dim; ++c)
                      w *= on_grid ? kernel_1d[c][grid_index[c][q]] :
                                     kernel_values[q * dim + c];
                    if (w == 0.)
                      continue;
                    entry.marker.push_back(m);
                    entry.weight.push_back(w);
                    entry.q_index.push_back(q);
                    entry_offsets.push_back(d);
                    double *M = &moments[m * stride];
                    M[0] += w;
                    for (unsigned int a = 0; a < dim; ++a)
                      {
                        M[1 + a] += w * d[a];
                        for (unsigned int b = 0; b < dim; ++b)
                          M[1 + dim + a * dim + b] += w * d[a] * d[b];
                      }
                  }
              }
            if (!entry.marker.empty())
              {
                entries.push_back(std::move(entry));
                offsets.push_back(std::move(entry_offsets));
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
            const double *c = &correction[entries[e].marker[k] * (1 + dim)];
            double        f = c[0];
            for (unsigned int a = 0; a < dim; ++a)
              f += c[1 + a] * offsets[e][k][a];
            entries[e].weight[k] *= f;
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
      const auto                    &fe = dofs.get_fe();
      std::unique_ptr<FEValues<dim>> fe_values;
      if (method == Method::regularized_delta)
        fe_values = std::make_unique<FEValues<dim>>(fe,
                                                    QGauss<dim>(n_quadrature),
                                                    flags);
      for (const auto &entry : entries)
        {
          if (method == Method::point_evaluation)
            fe_values = std::make_unique<FEValues<dim>>(fe,
                                                        Quadrature<dim>(
                                                          entry.unit_points),
                                                        flags);
          fe_values->reinit(entry.cell);
          body(entry, *fe_values);
        }
    }



    template <int dim>
    unsigned int
    DeltaCoupling<dim>::point_of(const CellEntry   &entry,
                                 const unsigned int k) const
    {
      return method == Method::regularized_delta ? entry.q_index[k] : k;
    }



    template <int dim>
    template <typename AtPoints>
    std::vector<double>
    DeltaCoupling<dim>::sum_over_contributions(
      const VectorType  &vector,
      const UpdateFlags  flags,
      const unsigned int values_per_marker,
      AtPoints           at_points) const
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
          entry.cell->get_dof_values(vector, local);
          at.assign(fe_values.n_quadrature_points * values_per_marker, 0.);
          at_points(fe_values, local, at.data());
          for (unsigned int k = 0; k < entry.marker.size(); ++k)
            {
              const double  w   = entry.weight[k];
              const double *a   = &at[point_of(entry, k) * values_per_marker];
              double       *sum = &sums[entry.marker[k] * values_per_marker];
              for (unsigned int v = 0; v < values_per_marker; ++v)
                sum[v] += w * a[v];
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
      const std::vector<double> sums = sum_over_contributions(
        velocity,
        update_values,
        dim,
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
      const std::vector<double> sums = sum_over_contributions(
        velocity,
        update_gradients,
        dim * dim,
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
          at.assign(fe_values.n_quadrature_points, Tensor<1, dim>());
          for (unsigned int k = 0; k < entry.marker.size(); ++k)
            at[point_of(entry, k)]
              += entry.weight[k] * vectors[entry.marker[k]];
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
