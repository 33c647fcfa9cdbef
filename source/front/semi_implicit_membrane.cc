#include <cellfront/front/front.h>
#include <cellfront/front/membrane_law.h>
#include <cellfront/front/semi_implicit_membrane.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/symmetric_tensor.h>

#include <algorithm>
#include <cmath>

namespace cellfront
{
  namespace front
  {
    using namespace dealii;

    namespace
    {
      /// The 2x2 (dim x dim) stiffness of each segment, K_k = a ss^T +
      /// b (I - ss^T) with s the unit segment, acting on the difference of
      /// the displacements of its two markers.
      template <int dim>
      struct SegmentStiffness
      {
        std::vector<Tensor<2, dim>>          blocks;
        const std::vector<PointSpring<dim>> &springs;

        SegmentStiffness(const Front<dim>                    &front,
                         const MembraneLaw                   &law,
                         const std::vector<PointSpring<dim>> &springs)
          : blocks(front.n_markers())
          , springs(springs)
        {
          for (unsigned int k = 0; k < front.n_markers(); ++k)
            {
              const Tensor<1, dim> s  = front.segment(k);
              const double         l  = s.norm();
              const double         l0 = front.reference_length(k);
              const double         stretch_stiffness
                = std::max(law.tension_derivative(l / l0), 0.) / l0;
              const double geometric_stiffness
                = std::max(law.tension(l / l0), 0.) / l;
              const Tensor<2, dim> ss = outer_product(s, s) / (l * l);
              blocks[k]               = geometric_stiffness
                          * Tensor<2, dim>(unit_symmetric_tensor<dim>());
              blocks[k] += (stretch_stiffness - geometric_stiffness) * ss;
            }
        }

        /// y = K v.
        void
        vmult(const std::vector<Tensor<1, dim>> &v,
              std::vector<Tensor<1, dim>>       &y) const
        {
          const unsigned int n = v.size();
          y.assign(n, Tensor<1, dim>());
          for (unsigned int k = 0; k < n; ++k)
            {
              const unsigned int   next = (k + 1) % n;
              const Tensor<1, dim> f    = blocks[k] * (v[next] - v[k]);
              y[k] -= f;
              y[next] += f;
            }
          for (const auto &spring : springs)
            {
              const Tensor<1, dim> f
                = spring.stiffness
                  * (spring.wa * v[spring.a] + spring.wb * v[spring.b]);
              y[spring.a] += spring.wa * f;
              y[spring.b] += spring.wb * f;
            }
        }
      };

      template <int dim>
      double
      dot(const std::vector<Tensor<1, dim>> &a,
          const std::vector<Tensor<1, dim>> &b)
      {
        double s = 0;
        for (unsigned int i = 0; i < a.size(); ++i)
          s += a[i] * b[i];
        return s;
      }
    } // namespace



    template <int dim>
    std::vector<Tensor<1, dim>>
    stiffness_times_implicit_displacement(
      const Front<dim>                    &front,
      const MembraneLaw                   &law,
      const std::vector<PointSpring<dim>> &springs,
      const std::vector<Tensor<1, dim>>   &rhs,
      const std::vector<double>           &dt_times_mobility,
      ImplicitSolveInfo                   &info,
      const double                         tolerance)
    {
      const unsigned int n = front.n_markers();
      AssertDimension(dt_times_mobility.size(), n);
      std::vector<double> shift(n);
      for (unsigned int i = 0; i < n; ++i)
        {
          AssertThrow(dt_times_mobility[i] > 0,
                      ExcMessage("the semi-implicit membrane force needs a "
                                 "positive step and mobility."));
          shift[i] = 1. / dt_times_mobility[i];
        }
      AssertDimension(rhs.size(), n);
      const SegmentStiffness<dim> K(front, law, springs);

      // CG on (diag(1 / (dt m_i)) + K) dX = b, from dX = 0.
      std::vector<Tensor<1, dim>> dx(n), r = rhs, p = rhs, q(n);
      double                      rr      = dot(r, r);
      const double                stop_rr = tolerance * tolerance * rr;
      info                                = ImplicitSolveInfo();
      info.converged                      = rr == 0.;
      // Exact arithmetic needs at most dim n iterations.
      for (unsigned int it = 0; it < dim * n + 10 && !info.converged; ++it)
        {
          K.vmult(p, q);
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

      std::vector<Tensor<1, dim>> k_dx;
      K.vmult(dx, k_dx);
      return k_dx;
    }



    template std::vector<Tensor<1, 2>>
    stiffness_times_implicit_displacement(const Front<2> &,
                                          const MembraneLaw &,
                                          const std::vector<PointSpring<2>> &,
                                          const std::vector<Tensor<1, 2>> &,
                                          const std::vector<double> &,
                                          ImplicitSolveInfo &,
                                          const double);
  } // namespace front
} // namespace cellfront
