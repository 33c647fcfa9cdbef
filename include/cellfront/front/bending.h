#pragma once

#include <deal.II/base/tensor.h>

#include <vector>

namespace cellfront
{
  namespace front
  {
    template <int dim>
    class Front;

    /**
     * Bending rigidity of a ring: the discrete energy
     *   E_b = kb / 2 sum_k (kappa_k - kappa_k,ref)^2 lbar_k,
     * with kappa_k = theta_k / lbar_k, theta_k the turning angle at marker k
     * and lbar_k the mean length of its two segments (the reference values
     * from the reference shape), so that E_b tends to
     * kb / 2 int (kappa - kappa_ref)^2 ds. The reference shape is
     * stress-free, as for the elastic laws. Forces are minus the exact
     * gradient of E_b; the caller skips both when kb = 0.
     */
    template <int dim>
    void
    add_bending_forces(const Front<dim>                    &front,
                       const double                         rigidity,
                       std::vector<dealii::Tensor<1, dim>> &forces);

    template <int dim>
    double
    bending_energy(const Front<dim> &front, const double rigidity);
  } // namespace front
} // namespace cellfront
