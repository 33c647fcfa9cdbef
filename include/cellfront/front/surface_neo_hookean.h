#pragma once

#include <cellfront/front/surface_law.h>

namespace cellfront
{
  namespace front
  {
    /**
     * The neo-Hookean membrane of an incompressible thin sheet (Barthes-Biesel
     * & Rallison 1981; Ramanujan & Pozrikidis 1998, Eq. 2.8):
     * W = G_s / 2 (I1 - 3 + 1 / J^2). Strain-softening in area; small-strain
     * area-dilatation modulus K = 3 G_s. Isotropic tension at stretch l:
     * G_s (1 - l^-6).
     */
    class SurfaceNeoHookean final : public SurfaceLaw
    {
    public:
      using SurfaceLaw::SurfaceLaw;

      double
      energy_density(const double I1, const double J) const override
      {
        return 0.5 * shear_modulus * (I1 - 3. + 1. / (J * J));
      }
      double
      energy_derivative_I1(const double, const double) const override
      {
        return 0.5 * shear_modulus;
      }
      double
      energy_derivative_J(const double, const double J) const override
      {
        return -shear_modulus / (J * J * J);
      }
      double
      area_dilatation_modulus() const override
      {
        return 3. * shear_modulus;
      }
    };
  } // namespace front
} // namespace cellfront
