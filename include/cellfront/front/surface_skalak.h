#pragma once

#include <cellfront/front/surface_law.h>

namespace cellfront
{
  namespace front
  {
    /**
     * The Skalak et al. (1973) membrane: W = G_s / 4 (I1s^2 + 2 I1s - 2 I2s
     * + C I2s^2), I1s = I1 - 2, I2s = J^2 - 1. C is the area-dilatation
     * parameter (C >> 1: nearly area-incompressible, a red cell); small-strain
     * area-dilatation modulus K = G_s (1 + 2 C). Strain-hardening. Isotropic
     * tension at stretch l: G_s (l^2 - 1) (1 + C l^2 (l^2 + 1)).
     */
    class SurfaceSkalak final : public SurfaceLaw
    {
    public:
      SurfaceSkalak(const double shear_modulus, const double area_dilatation)
        : SurfaceLaw(shear_modulus)
        , C(area_dilatation)
      {}

      double
      energy_density(const double I1, const double J) const override
      {
        const double I1s = I1 - 2., I2s = J * J - 1.;
        return 0.25 * shear_modulus
               * (I1s * I1s + 2. * I1s - 2. * I2s + C * I2s * I2s);
      }
      double
      energy_derivative_I1(const double I1, const double) const override
      {
        return 0.5 * shear_modulus * (I1 - 1.);
      }
      double
      energy_derivative_J(const double, const double J) const override
      {
        return shear_modulus * J * (C * (J * J - 1.) - 1.);
      }
      double
      area_dilatation_modulus() const override
      {
        return shear_modulus * (1. + 2. * C);
      }

      const double C;
    };
  } // namespace front
} // namespace cellfront
