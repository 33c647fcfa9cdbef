#pragma once

#include <cellfront/front/membrane_law.h>

namespace cellfront
{
  namespace front
  {
    /**
     * Linear (Hookean) ring: T = E (eps - 1), the law of Breyiannis &
     * Pozrikidis (2000), whose capsule-in-shear curves validate the coupling
     * (doc/capsule_shear.md). Small-strain modulus E.
     */
    class Hookean : public MembraneLaw
    {
    public:
      using MembraneLaw::MembraneLaw;

      double
      tension(const double stretch) const override
      {
        return stiffness * (stretch - 1.);
      }
      double
      tension_derivative(const double) const override
      {
        return stiffness;
      }
      double
      energy_density(const double stretch) const override
      {
        return 0.5 * stiffness * (stretch - 1.) * (stretch - 1.);
      }
    };
  } // namespace front
} // namespace cellfront
