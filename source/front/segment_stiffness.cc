#include <cellfront/front/front.h>
#include <cellfront/front/membrane_law.h>
#include <cellfront/front/segment_stiffness.h>

#include <deal.II/base/symmetric_tensor.h>

#include <algorithm>

namespace cellfront
{
  namespace front
  {
    using namespace dealii;

    template <int dim>
    SegmentStiffness<dim>::SegmentStiffness(const Front<dim>  &front,
                                            const MembraneLaw &law)
      : blocks(front.n_markers())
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



    template <int dim>
    void
    SegmentStiffness<dim>::vmult(const std::vector<Tensor<1, dim>> &v,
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
    }

    template class SegmentStiffness<2>;
  } // namespace front
} // namespace cellfront
