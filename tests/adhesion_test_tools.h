// Shared pieces of the adhesion .cc tests that run without a scene: the
// physical units of the source paper's Table 1 (R = 6.5 um, k = 2000 1/s,
// mu0 = 0.8 mPa s), and the lift at constant speed.
#pragma once

#include <cellfront/adhesion/bond_kinetics.h>
#include <cellfront/core/units.h>

#include <deal.II/base/parameter_acceptor.h>

#include <utility>

namespace cellfront_tests
{
  /// Declare and parse every ParameterAcceptor with the units of Table 1
  /// into `units`.
  inline void
  set_table1_units(cellfront::Units &units)
  {
    using dealii::ParameterAcceptor;
    ParameterAcceptor::declare_all_parameters();
    ParameterAcceptor::prm.parse_input_from_string(
      "subsection units\n set system = physical\n"
      " set cell radius = 6.5\n set shear rate = 2000\n"
      "end\n");
    ParameterAcceptor::parse_all_parameters();
    units.set_reference_viscosity(0.8e-3);
  }

  /**
   * A lift at speed v [m/s] in steps of dt [s]: every cluster sees l_x =
   * 0.6 um + v t. Returns the step at which a bare cluster (the kinetics
   * alone, from the equilibrium at l_b0) breaks, and the step at which
   * `lift(l_x)` (move the membrane to l_x, advance its microvilli by dt,
   * return true once none is bonded) reports all broken; 0 if not within
   * 5000 steps.
   */
  template <class Lift>
  std::pair<unsigned int, unsigned int>
  lift_rupture_steps(const cellfront::adhesion::BondKinetics &kinetics,
                     const double                             v,
                     const double                             dt,
                     Lift                                   &&lift)
  {
    double       N    = kinetics.equilibrium(kinetics.parameters().bond_length);
    unsigned int bare = 0, coupled = 0;
    for (unsigned int step = 1; step <= 5000 && (!bare || !coupled); ++step)
      {
        const double lx = 0.6e-6 + v * step * dt;
        if (!bare)
          {
            kinetics.advance(N,
                             kinetics.bond_length(lx, kinetics.bonds(N)),
                             dt);
            if (kinetics.bonds(N) < 1.)
              bare = step;
          }
        if (!coupled && lift(lx))
          coupled = step;
      }
    return {bare, coupled};
  }
} // namespace cellfront_tests
