#pragma once

#include <deal.II/base/array_view.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <utility>
#include <vector>

namespace cellfront
{
  namespace front
  {
    /// A spring that ties a point of a membrane, x = sum_i w_i x_i over
    /// some of its markers, to a fixed point: the force -K (dx) on that
    /// point, shared among the same markers with the same weights (a bond
    /// cluster: two markers of a segment in 2D, a triangle's vertices or a
    /// load patch in 3D). K symmetric positive semidefinite.
    template <int dim>
    struct PointSpring
    {
      std::vector<std::pair<unsigned int, double>> markers;
      dealii::Tensor<2, dim>                       stiffness;
    };

    /// y += the springs' stiffness times v: w_i K sum_j w_j v_j.
    template <int dim>
    void
    add_spring_stiffness(const std::vector<PointSpring<dim>>       &springs,
                         const std::vector<dealii::Tensor<1, dim>> &v,
                         std::vector<dealii::Tensor<1, dim>>       &y)
    {
      for (const auto &spring : springs)
        {
          dealii::Tensor<1, dim> dx;
          for (const auto &[i, w] : spring.markers)
            dx += w * v[i];
          const dealii::Tensor<1, dim> f = spring.stiffness * dx;
          for (const auto &[i, w] : spring.markers)
            y[i] += w * f;
        }
    }

    /// A membrane's stiffness with the springs of its bonds added, for
    /// stiffness_times_shifted_solution() and linearized_forces().
    template <int dim, class Stiffness>
    struct StiffnessWithSprings
    {
      const Stiffness                     &elastic;
      const std::vector<PointSpring<dim>> &springs;

      void
      vmult(const std::vector<dealii::Tensor<1, dim>> &v,
            std::vector<dealii::Tensor<1, dim>>       &y) const
      {
        elastic.vmult(v, y);
        add_spring_stiffness(springs, v, y);
      }
    };

    /// How the linear solve of stiffness_times_shifted_solution() went.
    struct ImplicitSolveInfo
    {
      unsigned int iterations = 0;
      bool         converged  = false;
    };

    /**
     * K dX with (diag(1 / (dt m_i)) + K) dX = b solved by conjugate
     * gradients from dX = 0 to `tolerance` relative to b, for any
     * symmetric positive semidefinite `stiffness` with
     * vmult(v, y): y = K v (front::SegmentStiffness in 2D,
     * front::SurfaceStiffness in 3D, either with StiffnessWithSprings).
     * The shared step of both dimensions' semi-implicit membrane force.
     */
    template <int dim, class Stiffness>
    std::vector<dealii::Tensor<1, dim>>
    stiffness_times_shifted_solution(
      const Stiffness                           &stiffness,
      const std::vector<dealii::Tensor<1, dim>> &rhs,
      const std::vector<double>                 &dt_times_mobility,
      ImplicitSolveInfo                         &info,
      const double                               tolerance)
    {
      using Vector         = std::vector<dealii::Tensor<1, dim>>;
      const unsigned int n = rhs.size();
      AssertDimension(dt_times_mobility.size(), n);
      std::vector<double> shift(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          AssertThrow(dt_times_mobility[i] > 0,
                      dealii::ExcMessage(
                        "the semi-implicit membrane force needs a positive "
                        "step and mobility."));
          shift[i] = 1. / dt_times_mobility[i];
        }
      const auto dot = [n](const Vector &a, const Vector &b) {
        double s = 0;
        for (unsigned int i = 0; i < n; ++i)
          s += a[i] * b[i];
        return s;
      };
      Vector       dx(n), r = rhs, p = rhs, q(n);
      double       rr      = dot(r, r);
      const double stop_rr = tolerance * tolerance * rr;
      info                 = ImplicitSolveInfo();
      info.converged       = rr == 0.;
      // Exact arithmetic needs at most dim n iterations.
      for (unsigned int it = 0; it < dim * n + 10 && !info.converged; ++it)
        {
          stiffness.vmult(p, q);
          for (unsigned int i = 0; i < n; ++i)
            q[i] += shift[i] * p[i];
          const double alpha = rr / dot(p, q);
          for (unsigned int i = 0; i < n; ++i)
            {
              dx[i] += alpha * p[i];
              r[i] -= alpha * q[i];
            }
          const double rr_new = dot(r, r);
          info.iterations     = it + 1;
          info.converged      = rr_new <= stop_rr;
          const double beta   = rr_new / rr;
          rr                  = rr_new;
          for (unsigned int i = 0; i < n; ++i)
            p[i] = r[i] + beta * p[i];
        }
      Vector k_dx;
      stiffness.vmult(dx, k_dx);
      return k_dx;
    }

    /**
     * The forces a semi-implicit flow step spreads for one membrane:
     * F* = F - K dX with (I / (dt m_i) + K) dX = U^n / m + F - F_last
     * (coupling::ImmersedFronts::forces_for_step(); doc/numerics.md,
     * "Semi-implicit membrane force"). `velocity`: U^n at the markers,
     * `forces`: F (elastic, bonds included), `last_forces`: F_last, empty
     * before the first step (then dX = dt U^n). For a mode of stiffness k
     * the force seen by the fluid is divided by 1 + dt m k: backward Euler
     * of the stiff modes, the explicit force where dt m k << 1. K
     * annihilates translations, so K dX sums to zero. Throws if the solve
     * does not converge.
     */
    template <int dim, class Stiffness>
    std::vector<dealii::Tensor<1, dim>>
    linearized_forces(
      const Stiffness                                       &stiffness,
      const dealii::ArrayView<const dealii::Tensor<1, dim>> &velocity,
      const dealii::ArrayView<const dealii::Tensor<1, dim>> &forces,
      const dealii::ArrayView<const dealii::Tensor<1, dim>> &last_forces,
      const double                                           dt,
      const std::vector<double>                             &dt_times_mobility)
    {
      const unsigned int n = forces.size();
      AssertDimension(velocity.size(), n);
      AssertDimension(dt_times_mobility.size(), n);
      Assert((last_forces.size() == 0) || last_forces.size() == n,
             dealii::ExcDimensionMismatch(last_forces.size(), n));
      std::vector<dealii::Tensor<1, dim>> rhs(n);
      for (unsigned int i = 0; i < n; ++i)
        rhs[i] = velocity[i] * (dt / dt_times_mobility[i])
                 + ((last_forces.size() == 0) ? dealii::Tensor<1, dim>() :
                                                forces[i] - last_forces[i]);
      ImplicitSolveInfo                   info;
      std::vector<dealii::Tensor<1, dim>> result
        = stiffness_times_shifted_solution<dim>(stiffness,
                                                rhs,
                                                dt_times_mobility,
                                                info,
                                                1e-10);
      AssertThrow(info.converged,
                  dealii::ExcMessage(
                    "the semi-implicit membrane force did not converge in "
                    + std::to_string(info.iterations) + " iterations."));
      for (unsigned int i = 0; i < n; ++i)
        result[i] = forces[i] - result[i];
      return result;
    }
  } // namespace front
} // namespace cellfront
