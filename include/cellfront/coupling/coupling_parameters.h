#pragma once

#include <deal.II/base/parameter_acceptor.h>

#include <string>

namespace cellfront
{
  namespace coupling
  {
    /// Choices of the front-fluid coupling, shared by all cells of a scene
    /// (subsection "front coupling").
    class CouplingParameters : public dealii::ParameterAcceptor
    {
    public:
      CouplingParameters();

      std::string method = "regularized delta";
      /// The default: the one that registered as such.
      std::string  kernel;
      double       kernel_width_factor          = 1.;
      unsigned int quadrature_points            = 4;
      unsigned int finer_cell_quadrature_points = 0;
      std::string  indicator;
      double       indicator_width_factor = 1.;
      double       band_margin            = 2.;
      double       maximum_area_change    = 0.05;
      bool         conserve_area          = true;

      /// 'membrane force', parsed once.
      enum MembraneForce
      {
        explicit_force,
        semi_implicit_force
      };
      MembraneForce membrane_force      = explicit_force;
      double        mobility_constant   = 1.;
      bool          semi_implicit_bonds = false;

    private:
      std::string membrane_force_name = "explicit";
    };
  } // namespace coupling
} // namespace cellfront
