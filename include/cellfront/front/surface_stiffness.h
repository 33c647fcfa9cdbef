#pragma once

#include <cellfront/front/work_share.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <vector>

namespace cellfront
{
  namespace front
  {
    class TriangulatedSurface;
    class SurfaceReference;
    class SurfaceLaw;

    /**
     * The semidefinite part of the stiffness K = -dF/dX of a triangulated
     * membrane's elastic vertex forces F (add_surface_elastic_forces()), for
     * the semi-implicit membrane force in 3D: the counterpart of the 2D
     * segments' front::SegmentStiffness.
     *
     * A triangle's energy A0 W depends on its vertices only through its
     * metric g = (e1.e1, e1.e2, e2.e2) (e1, e2 its edges from vertex 0), so
     * its Hessian splits exactly into
     *
     *   B^T C B      (C = d^2(A0 W)/dg^2, B = dg/dX: the material part)
     * + M (x) I_3    (M = [[2 S11, S12], [S12, 2 S22]] on the edges,
     *                 S = d(A0 W)/dg: the geometric part, the tension).
     *
     * Where both C (3 x 3) and M (2 x 2) are semidefinite (the neo-Hookean
     * law in tension) that is the exact Hessian, and semidefinite. Where
     * one is not (compression; the Skalak law's C at a large area stretch),
     * the triangle's 6 x 6 Hessian on its edges loses the parts of its
     * negative eigenvalues, if it has any, so K stays semidefinite: a
     * direction that would soften is left explicit, as the 2D segments'
     * T / l < 0. C comes from central
     * differences of S (no law needs a second derivative of its own); S is
     * exact. K annihilates translations. Each rank computes the triangles
     * of its share; sum_over_ranks() completes the others.
     */
    class SurfaceStiffness
    {
    public:
      SurfaceStiffness(const TriangulatedSurface &surface,
                       const SurfaceReference    &reference,
                       const SurfaceLaw          &law,
                       const WorkShare           &share = {});

      /// Sum each triangle's blocks over the ranks (those a rank did not
      /// compute are zero there).
      void
      sum_over_ranks(const MPI_Comm communicator);

      /// y = K v, v and y one vector per vertex.
      void
      vmult(const std::vector<dealii::Tensor<1, 3>> &v,
            std::vector<dealii::Tensor<1, 3>>       &y) const;

      /// The number of triangles whose Hessian lost a negative eigenvalue.
      unsigned int
      n_clipped() const;

    private:
      /// One triangle's part of K, all doubles (summed over the ranks as
      /// one array).
      struct TriangleBlock
      {
        /// d^2(A0 W) / d(d1, d2)^2 on the edges' displacements, clipped.
        dealii::Tensor<2, 6> hessian;
        double               clipped;
      };
      unsigned int n_vertex;
      /// The surface's own connectivity (the stiffness lives within one
      /// step, while the surface's vertices are fixed).
      const std::vector<std::array<unsigned int, 3>> &vertices;
      std::vector<TriangleBlock>                      blocks;
    };
  } // namespace front
} // namespace cellfront
