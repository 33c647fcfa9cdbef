#pragma once

#include <deal.II/base/tensor.h>

#include <vector>

namespace cellfront
{
  namespace front
  {
    template <int dim>
    class Front;
    class MembraneLaw;

    /**
     * The semidefinite part of the stiffness K = -dF/dX of a front's
     * elastic marker forces F (add_elastic_forces()), for the semi-implicit
     * membrane force in 2D: the counterpart of the 3D triangles'
     * front::SurfaceStiffness, used with linearized_forces() and
     * stiffness_times_shifted_solution() (front/semi_implicit_membrane.h).
     *
     * K is assembled segment by segment, K_k = a ss^T + b (I - ss^T) with s
     * the unit segment acting on the difference of its markers'
     * displacements: a = dT/deps / l0 (stretching along the segment) and
     * b = T / l (the geometric stiffness across it), each clipped at zero
     * so that K stays semidefinite: a compressed segment is left explicit.
     * Bending is not included. K annihilates translations.
     */
    template <int dim>
    class SegmentStiffness
    {
    public:
      SegmentStiffness(const Front<dim> &front, const MembraneLaw &law);

      /// y = K v, v and y one vector per marker.
      void
      vmult(const std::vector<dealii::Tensor<1, dim>> &v,
            std::vector<dealii::Tensor<1, dim>>       &y) const;

    private:
      /// K_k of segment k (from marker k to k + 1).
      std::vector<dealii::Tensor<2, dim>> blocks;
    };
  } // namespace front
} // namespace cellfront
