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
        std::vector<Tensor<2, dim>> blocks;

        SegmentStiffness(const Front<dim> &front, const MembraneLaw &law)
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
        }
      };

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
      AssertDimension(dt_times_mobility.size(), front.n_markers());
      AssertDimension(rhs.size(), front.n_markers());
      const SegmentStiffness<dim> elastic(front, law);
      return stiffness_times_shifted_solution<dim>(
        StiffnessWithSprings<dim, SegmentStiffness<dim>>{elastic, springs},
        rhs,
        dt_times_mobility,
        info,
        tolerance);
    }



    template <int dim>
    std::vector<Tensor<1, dim>>
    linearized_front_forces(const Front<dim>                      &front,
                            const MembraneLaw                     &law,
                            const std::vector<PointSpring<dim>>   &springs,
                            const ArrayView<const Tensor<1, dim>> &velocity,
                            const ArrayView<const Tensor<1, dim>> &forces,
                            const ArrayView<const Tensor<1, dim>> &last_forces,
                            const double                           dt,
                            const std::vector<double> &dt_times_mobility)
    {
      AssertDimension(forces.size(), front.n_markers());
      const SegmentStiffness<dim> elastic(front, law);
      return linearized_forces<dim>(
        StiffnessWithSprings<dim, SegmentStiffness<dim>>{elastic, springs},
        velocity,
        forces,
        last_forces,
        dt,
        dt_times_mobility);
    }



    template std::vector<Tensor<1, 2>>
    linearized_front_forces(const Front<2> &,
                            const MembraneLaw &,
                            const std::vector<PointSpring<2>> &,
                            const ArrayView<const Tensor<1, 2>> &,
                            const ArrayView<const Tensor<1, 2>> &,
                            const ArrayView<const Tensor<1, 2>> &,
                            const double,
                            const std::vector<double> &);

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
