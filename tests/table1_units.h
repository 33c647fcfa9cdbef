// The physical units of the source paper's Table 1 for .cc tests that run
// without a scene: R = 6.5 um, k = 2000 1/s, mu0 = 0.8 mPa s.
#pragma once

#include <cellfront/core/units.h>

#include <deal.II/base/parameter_acceptor.h>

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
} // namespace cellfront_tests
