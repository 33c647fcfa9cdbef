#include <cellfront/front/surface_law.h>
#include <cellfront/front/surface_stiffness.h>
#include <cellfront/front/triangulated_surface.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/symmetric_tensor.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/lapack_full_matrix.h>
#include <deal.II/lac/vector.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cellfront
{
  namespace front
  {
    using namespace dealii;

    namespace
    {
      /// S = d(A0 W)/dg at the metric g = (g11, g12, g22) of a triangle with
      /// reference area A0 and inverse reference metric Gi:
      /// I1 = Gi0 g11 + 2 Gi1 g12 + Gi2 g22, J = sqrt(det g) / (2 A0).
      Tensor<1, 3>
      energy_gradient(const SurfaceLaw            &law,
                      const std::array<double, 3> &Gi,
                      const double                 A0,
                      const Tensor<1, 3>          &g)
      {
        const double det = g[0] * g[2] - g[1] * g[1];
        AssertThrow(det > 0,
                    ExcMessage("a membrane triangle has collapsed to zero "
                               "area."));
        const double I1   = Gi[0] * g[0] + 2. * Gi[1] * g[1] + Gi[2] * g[2];
        const double J    = std::sqrt(det) / (2. * A0);
        const double W_I1 = law.energy_derivative_I1(I1, J);
        const double W_J  = law.energy_derivative_J(I1, J);
        const double c    = W_J * J / (2. * det);
        Tensor<1, 3> S;
        S[0] = A0 * (W_I1 * Gi[0] + c * g[2]);
        S[1] = A0 * (2. * W_I1 * Gi[1] - 2. * c * g[1]);
        S[2] = A0 * (W_I1 * Gi[2] + c * g[0]);
        return S;
      }

      /// Whether a symmetric matrix has no eigenvalue below -1e-12 of its
      /// largest (round-off of a zero one).
      template <int n>
      bool
      is_semidefinite(const SymmetricTensor<2, n> &a)
      {
        const auto lambda = eigenvalues(a); // descending
        return lambda[n - 1] >= -1e-12 * std::abs(lambda[0]);
      }

      /// `a` less its negative eigenvalues' parts (LAPACK's syevx for those
      /// only); `clipped` tells whether there were any.
      Tensor<2, 6>
      semidefinite_part(const Tensor<2, 6> &a, bool &clipped)
      {
        LAPACKFullMatrix<double> matrix(6, 6);
        double                   largest = 0;
        for (unsigned int i = 0; i < 6; ++i)
          for (unsigned int j = 0; j < 6; ++j)
            {
              matrix(i, j) = a[i][j];
              largest      = std::max(largest, std::abs(a[i][j]));
            }
        Vector<double>     lambda;
        FullMatrix<double> vectors;
        matrix.compute_eigenvalues_symmetric(
          -std::numeric_limits<double>::max(),
          -1e-12 * largest,
          0.,
          lambda,
          vectors);
        clipped             = lambda.size() > 0;
        Tensor<2, 6> result = a;
        for (unsigned int k = 0; k < lambda.size(); ++k)
          for (unsigned int i = 0; i < 6; ++i)
            for (unsigned int j = 0; j < 6; ++j)
              result[i][j] -= lambda[k] * vectors(i, k) * vectors(j, k);
        return result;
      }
    } // namespace



    SurfaceStiffness::SurfaceStiffness(const TriangulatedSurface &surface,
                                       const SurfaceReference    &reference,
                                       const SurfaceLaw          &law,
                                       const WorkShare           &share)
      : n_vertex(surface.n_vertices())
      , vertices(surface.connectivity())
      , blocks(surface.n_triangles(), TriangleBlock{})
    {
      AssertDimension(surface.n_triangles(), reference.n_triangles());
      const auto &x            = surface.positions();
      const auto [first, last] = share.range(surface.n_triangles());
      for (unsigned int t = first; t < last; ++t)
        {
          const auto        &v  = vertices[t];
          const Tensor<1, 3> e1 = x[v[1]] - x[v[0]];
          const Tensor<1, 3> e2 = x[v[2]] - x[v[0]];
          Tensor<1, 3>       g;
          g[0]                  = e1 * e1;
          g[1]                  = e1 * e2;
          g[2]                  = e2 * e2;
          const auto        &Gi = reference.inverse_metric(t);
          const double       A0 = reference.area(t);
          const Tensor<1, 3> S  = energy_gradient(law, Gi, A0, g);
          // C by central differences of the exact S: error O(delta^2)
          // relative, with delta 1e-5 of the metric's scale.
          const double          delta = 1e-5 * 0.5 * (g[0] + g[2]);
          SymmetricTensor<2, 3> C;
          for (unsigned int l = 0; l < 3; ++l)
            {
              Tensor<1, 3> up = g, down = g;
              up[l] += delta;
              down[l] -= delta;
              const Tensor<1, 3> dS = (energy_gradient(law, Gi, A0, up)
                                       - energy_gradient(law, Gi, A0, down))
                                      / (2. * delta);
              for (unsigned int k = 0; k < 3; ++k)
                C[k][l] += (k == l ? 1. : 0.5) * dS[k];
            }
          SymmetricTensor<2, 2> M;
          M[0][0] = 2. * S[0];
          M[0][1] = S[1];
          M[1][1] = 2. * S[2];
          // H on the edges' displacements (d1, d2): B^T C B + M (x) I_3, with
          // the rows of B = dg/d(d1, d2): (2 e1, 0), (e2, e1), (0, 2 e2).
          std::array<Tensor<1, 6>, 3> B;
          for (unsigned int i = 0; i < 3; ++i)
            {
              B[0][i]     = 2. * e1[i];
              B[1][i]     = e2[i];
              B[1][3 + i] = e1[i];
              B[2][3 + i] = 2. * e2[i];
            }
          Tensor<2, 6> H;
          for (unsigned int k = 0; k < 3; ++k)
            for (unsigned int l = 0; l < 3; ++l)
              H += C[k][l] * outer_product(B[k], B[l]);
          for (unsigned int a = 0; a < 2; ++a)
            for (unsigned int b = 0; b < 2; ++b)
              for (unsigned int i = 0; i < 3; ++i)
                H[3 * a + i][3 * b + i] += M[a][b];
          // Both parts semidefinite (the neo-Hookean law in tension): H is.
          // Otherwise H itself is clipped, so that the material stiffness
          // still offsets a compression where it can.
          bool clipped      = false;
          blocks[t].hessian = is_semidefinite(C) && is_semidefinite(M) ?
                                H :
                                semidefinite_part(H, clipped);
          blocks[t].clipped = clipped ? 1. : 0.;
        }
    }



    void
    SurfaceStiffness::sum_over_ranks(const MPI_Comm communicator)
    {
      if (Utilities::MPI::n_mpi_processes(communicator) == 1 || blocks.empty())
        return;
      static_assert(sizeof(TriangleBlock) % sizeof(double) == 0,
                    "a triangle's block must be an array of doubles.");
      const std::size_t n
        = blocks.size() * sizeof(TriangleBlock) / sizeof(double);
      double *data = reinterpret_cast<double *>(blocks.data());
      Utilities::MPI::sum(ArrayView<const double>(data, n),
                          communicator,
                          ArrayView<double>(data, n));
    }



    void
    SurfaceStiffness::vmult(const std::vector<Tensor<1, 3>> &v,
                            std::vector<Tensor<1, 3>>       &y) const
    {
      AssertDimension(v.size(), n_vertex);
      y.assign(n_vertex, Tensor<1, 3>());
      for (unsigned int t = 0; t < blocks.size(); ++t)
        {
          const auto  &i  = vertices[t];
          const auto   d1 = v[i[1]] - v[i[0]];
          const auto   d2 = v[i[2]] - v[i[0]];
          Tensor<1, 6> d;
          for (unsigned int k = 0; k < 3; ++k)
            {
              d[k]     = d1[k];
              d[3 + k] = d2[k];
            }
          const Tensor<1, 6> h = blocks[t].hessian * d;
          const Tensor<1, 3> h1({h[0], h[1], h[2]});
          const Tensor<1, 3> h2({h[3], h[4], h[5]});
          y[i[0]] -= h1 + h2;
          y[i[1]] += h1;
          y[i[2]] += h2;
        }
    }



    unsigned int
    SurfaceStiffness::n_clipped() const
    {
      unsigned int n = 0;
      for (const auto &b : blocks)
        n += b.clipped > 0 ? 1 : 0;
      return n;
    }
  } // namespace front
} // namespace cellfront
