#include <cellfront/front/bending.h>
#include <cellfront/front/front.h>

namespace cellfront
{
  namespace front
  {
    using namespace dealii;

    namespace
    {
      /// grad of the direction angle of s: perp(s) / |s|^2.
      Tensor<1, 2>
      angle_gradient(const Tensor<1, 2> &s)
      {
        return Tensor<1, 2>({-s[1], s[0]}) / s.norm_square();
      }

      /// Discrete curvature at marker k (turning angle over the mean length
      /// of the two segments) now and in the reference state, and that mean
      /// length now.
      struct Curvature
      {
        double kappa, kappa_ref, lbar;
      };

      template <int dim>
      Curvature
      curvature(const Front<dim> &front, const unsigned int k)
      {
        const unsigned int n    = front.n_markers();
        const unsigned int prev = (k + n - 1) % n;
        const double       lbar
          = 0.5 * (front.segment(prev).norm() + front.segment(k).norm());
        const double lbar_ref
          = 0.5 * (front.reference_length(prev) + front.reference_length(k));
        return {front.turning_angle(k) / lbar,
                front.reference_turning_angle(k) / lbar_ref,
                lbar};
      }
    } // namespace



    template <int dim>
    void
    add_bending_forces(const Front<dim>            &front,
                       const double                 kb,
                       std::vector<Tensor<1, dim>> &forces)
    {
      // E = kb/2 sum_k (kappa_k - kappa_ref,k)^2 lbar_k with kappa_k =
      // theta_k / lbar_k, so dE = kb sum_k [(kappa - kappa_ref) d theta_k
      // - (kappa^2 - kappa_ref^2) / 2 d lbar_k].
      const unsigned int n = front.n_markers();
      forces.resize(n);
      for (unsigned int k = 0; k < n; ++k)
        {
          const unsigned int prev = (k + n - 1) % n, next = (k + 1) % n;
          const Curvature    c      = curvature(front, k);
          const double       moment = kb * (c.kappa - c.kappa_ref);
          const double       pull
            = 0.5 * kb * (c.kappa * c.kappa - c.kappa_ref * c.kappa_ref);
          const Tensor<1, dim> s_in  = front.segment(prev),
                               s_out = front.segment(k);
          const Tensor<1, dim> p_in  = angle_gradient(s_in),
                               p_out = angle_gradient(s_out);
          const Tensor<1, dim> t_in  = s_in / s_in.norm(),
                               t_out = s_out / s_out.norm();
          // d theta_k: p_out at x_{k+1}, -p_out - p_in at x_k, p_in at
          // x_{k-1}; d lbar_k: t_out/2, (t_in - t_out)/2, -t_in/2.
          forces[next] -= moment * p_out - pull * 0.5 * t_out;
          forces[k] += moment * (p_out + p_in) + pull * 0.5 * (t_in - t_out);
          forces[prev] -= moment * p_in + pull * 0.5 * t_in;
        }
    }



    template <int dim>
    double
    bending_energy(const Front<dim> &front, const double kb)
    {
      const unsigned int n      = front.n_markers();
      double             energy = 0;
      for (unsigned int k = 0; k < n; ++k)
        {
          const Curvature c = curvature(front, k);
          energy += 0.5 * kb * (c.kappa - c.kappa_ref) * (c.kappa - c.kappa_ref)
                    * c.lbar;
        }
      return energy;
    }



    template void
    add_bending_forces(const Front<2> &,
                       const double,
                       std::vector<Tensor<1, 2>> &);
    template double
    bending_energy(const Front<2> &, const double);
  } // namespace front
} // namespace cellfront
