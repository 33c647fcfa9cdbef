#pragma once

#include <cellfront/front/membrane_law.h>

namespace cellfront
{
  namespace front
  {
    /**
     * The source paper's law (its Eq. 12, after Bagchi et al. 2005):
     * T = Eh (eps^3 - 1) / eps^(3/2), eps = l / l_ref (the paper's sentence
     * has the inverse ratio, a misprint: doc/model.md). Small-strain modulus
     * dT/deps(1) = 3 Eh.
     */
    class NeoHookean : public MembraneLaw
    {
    public:
      using MembraneLaw::MembraneLaw;

      double
      tension(const double stretch) const override;
      double
      tension_derivative(const double stretch) const override;
      double
      energy_density(const double stretch) const override;
    };
  } // namespace front
} // namespace cellfront
