#pragma once

#include <cellfront/core/user_function.h>

#include <deal.II/base/parameter_acceptor.h>

#include <deal.II/lac/affine_constraints.h>

#include <deal.II/dofs/dof_handler.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace cellfront
{
  class Units;

  namespace flow
  {
    /**
     * Velocity boundary conditions on the sides of the channel (ids as in
     * ChannelMesh: 0 inlet, 1 outlet, 2 bottom, 3 top, and in 3D 4 front, 5
     * back). Each side has a type:
     *
     * - no-slip: u = 0.
     * - velocity: u = g(x, t) from the side's 'velocity' function (moving
     *   walls, manufactured solutions), in the file's units.
     * - poiseuille: u = (y (1 - y/H) r(t), 0) in solver units, i.e. wall shear
     *   rate k (the units' shear rate in physical mode, 1 otherwise), with
     *   the ramp r(t) = (1 - cos(pi t / t_r)) / 2 for t < t_r, 1 after (the
     *   plane-channel profile, also in 3D).
     * - traction-free: (2 mu eps(u) - p I) n = 0.
     * - do-nothing: (mu grad u - p I) n = 0, for which fully developed
     *   Poiseuille flow is exact.
     * - periodic: both sides of a pair periodic, inlet with outlet
     *   (x-periodicity) or front with back (z-periodicity, 3D).
     */
    template <int dim>
    class BoundaryConditions : public dealii::ParameterAcceptor
    {
    public:
      BoundaryConditions();

      enum class Type
      {
        no_slip,
        velocity,
        poiseuille,
        traction_free,
        do_nothing,
        periodic
      };

      void
      initialize(const Units &units, const double channel_height);

      Type
      type(const unsigned int side) const
      {
        return types[side];
      }

      /// Sides of the channel: 2 dim.
      static constexpr unsigned int n_sides = 2 * dim;

      bool
      periodic_in_x() const
      {
        return types[0] == Type::periodic;
      }
      /// The periodic directions: 0 (inlet-outlet), 2 (front-back, 3D); the
      /// sides of direction d are 2 d and 2 d + 1.
      std::vector<unsigned int>
      periodic_directions() const
      {
        std::vector<unsigned int> d;
        for (unsigned int s = 0; s < n_sides; s += 2)
          if (types[s] == Type::periodic)
            d.push_back(s / 2);
        return d;
      }

      /// True when no side is open: pressure is then fixed up to a constant.
      bool
      pressure_has_null_space() const;

      /// Sides with a stress condition (traction-free or do-nothing).
      std::vector<dealii::types::boundary_id>
      open_sides() const;

      /// The do-nothing sides (where the momentum operator has a face term).
      std::vector<dealii::types::boundary_id>
      do_nothing_sides() const;

      /// Add Dirichlet velocity constraints at `time` (solver units), then
      /// periodicity, to `constraints` (which may hold hanging nodes).
      void
      make_velocity_constraints(
        const dealii::DoFHandler<dim>     &dof_handler,
        const double                       time,
        dealii::AffineConstraints<double> &constraints) const;

      /// Constraints of the pressure increment: zero on open sides, and
      /// periodicity.
      void
      make_pressure_constraints(
        const dealii::DoFHandler<dim>     &dof_handler,
        dealii::AffineConstraints<double> &constraints) const;

      /// Evaluate the 'velocity' function of every side of type velocity at
      /// the points (file units) at the times, before any work; throws
      /// naming the function when a value is not finite.
      void
      check_functions(const std::vector<dealii::Point<dim>> &points,
                      const std::vector<double>             &times) const;

      /// Ramp factor of the Poiseuille inflow at a time in solver units.
      double
      ramp(const double time) const;

      /// Whether the Dirichlet velocity values are the same at the times t0
      /// and t1 (solver units): no side of type velocity (whose function
      /// may depend on t) and the Poiseuille ramp at 1 at both.
      bool
      velocity_values_equal(const double t0, const double t1) const;

    private:
      std::array<std::string, n_sides> type_names;
      std::array<Type, n_sides>        types;
      double                           ramp_time = 0.;

      mutable std::vector<std::unique_ptr<UserFunction<dim>>>
        velocity_functions;

      double length_scale = 1., time_scale = 1., velocity_scale = 1.;
      double height = 1.;
    };
  } // namespace flow
} // namespace cellfront
