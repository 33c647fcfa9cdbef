#include <cellfront/core/scaled_function.h>
#include <cellfront/core/units.h>
#include <cellfront/flow/boundary_conditions.h>

#include <deal.II/base/function.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <map>
#include <sstream>

namespace cellfront
{
  namespace flow
  {
    using namespace dealii;

    namespace
    {
      const std::array<std::string, 6> side_names
        = {{"inlet", "outlet", "bottom", "top", "front", "back"}};

      template <int dim>
      class PoiseuilleInflow : public Function<dim>
      {
      public:
        PoiseuilleInflow(const double height, const double amplitude)
          : Function<dim>(dim)
          , height(height)
          , amplitude(amplitude)
        {}

        double
        value(const Point<dim> &p, const unsigned int component) const override
        {
          return component == 0 ? amplitude * p[1] * (1. - p[1] / height) : 0.;
        }

      private:
        const double height, amplitude;
      };
    } // namespace



    template <int dim>
    BoundaryConditions<dim>::BoundaryConditions()
      : ParameterAcceptor("/boundary conditions")
    {
      const std::array<std::string, 6> defaults = {{"poiseuille",
                                                    "do-nothing",
                                                    "no-slip",
                                                    "no-slip",
                                                    "no-slip",
                                                    "no-slip"}};
      for (unsigned int s = 0; s < n_sides; ++s)
        {
          type_names[s] = defaults[s];
          enter_subsection(side_names[s]);
          add_parameter("type",
                        type_names[s],
                        "Condition on the " + side_names[s]
                          + " side: no-slip | velocity | poiseuille | "
                            "traction-free | do-nothing | periodic.",
                        this->prm,
                        Patterns::Selection("no-slip|velocity|poiseuille|"
                                            "traction-free|do-nothing|"
                                            "periodic"));
          leave_subsection();
          velocity_functions.emplace_back(
            std::make_unique<UserFunction<dim>>("/boundary conditions/"
                                                  + side_names[s] + "/velocity",
                                                dim));
          set_zero_default(*velocity_functions.back(), dim);
        }
      add_parameter("inflow ramp time",
                    ramp_time,
                    "Time over which a poiseuille side ramps up from rest "
                    "[s or -] (0: full strength from the start).",
                    this->prm,
                    Patterns::Double(0));

      parse_parameters_call_back.connect([this]() {
        for (unsigned int s = 0; s < n_sides; ++s)
          {
            const std::string &n = type_names[s];
            types[s]             = n == "no-slip"       ? Type::no_slip :
                                   n == "velocity"      ? Type::velocity :
                                   n == "poiseuille"    ? Type::poiseuille :
                                   n == "traction-free" ? Type::traction_free :
                                   n == "do-nothing"    ? Type::do_nothing :
                                                          Type::periodic;
          }
        for (unsigned int s = 0; s < n_sides; s += 2)
          AssertThrow((types[s] == Type::periodic)
                        == (types[s + 1] == Type::periodic),
                      ExcMessage("boundary conditions/" + side_names[s]
                                 + "/type and " + side_names[s + 1]
                                 + "/type: 'periodic' must be given on both "
                                   "or on neither."));
        AssertThrow(types[2] != Type::periodic && types[3] != Type::periodic,
                    ExcMessage("boundary conditions/bottom, top/type: only "
                               "the inlet and outlet (and in 3D the front "
                               "and back) can be periodic."));
      });
    }



    template <int dim>
    void
    BoundaryConditions<dim>::initialize(const Units &units,
                                        const double channel_height)
    {
      length_scale   = units.length_scale;
      time_scale     = units.time_scale;
      velocity_scale = units.velocity_scale;
      height         = channel_height;
      std::ostringstream ramp;
      ramp << ramp_time;
      AssertThrow(std::isfinite(ramp_time / time_scale),
                  ExcMessage("boundary conditions/inflow ramp time = '"
                             + ramp.str()
                             + "': is not finite in solver units; the "
                               "allowed range is [0, finite)."));
    }



    template <int dim>
    double
    BoundaryConditions<dim>::ramp(const double time) const
    {
      const double tr = ramp_time / time_scale;
      if (tr <= 0. || time >= tr)
        return 1.;
      if (time <= 0.)
        return 0.;
      return 0.5 * (1. - std::cos(M_PI * time / tr));
    }



    template <int dim>
    void
    BoundaryConditions<dim>::check_functions(
      const std::vector<Point<dim>> &points,
      const std::vector<double>     &times) const
    {
      for (unsigned int s = 0; s < n_sides; ++s)
        if (types[s] == Type::velocity)
          velocity_functions[s]->check(points, times);
    }



    template <int dim>
    bool
    BoundaryConditions<dim>::pressure_has_null_space() const
    {
      return open_sides().empty();
    }



    template <int dim>
    std::vector<types::boundary_id>
    BoundaryConditions<dim>::open_sides() const
    {
      std::vector<types::boundary_id> ids;
      for (unsigned int s = 0; s < n_sides; ++s)
        if (types[s] == Type::traction_free || types[s] == Type::do_nothing)
          ids.push_back(s);
      return ids;
    }



    template <int dim>
    std::vector<types::boundary_id>
    BoundaryConditions<dim>::do_nothing_sides() const
    {
      std::vector<types::boundary_id> ids;
      for (unsigned int s = 0; s < n_sides; ++s)
        if (types[s] == Type::do_nothing)
          ids.push_back(s);
      return ids;
    }



    template <int dim>
    bool
    BoundaryConditions<dim>::velocity_values_equal(const double t0,
                                                   const double t1) const
    {
      for (unsigned int s = 0; s < n_sides; ++s)
        if (types[s] == Type::velocity)
          return false;
      return ramp(t0) == 1. && ramp(t1) == 1.;
    }



    template <int dim>
    void
    BoundaryConditions<dim>::make_velocity_constraints(
      const DoFHandler<dim>     &dof_handler,
      const double               time,
      AffineConstraints<double> &constraints) const
    {
      // Dirichlet values first, periodicity after, as in step-45: the
      // periodicity constraints then skip the wall dofs at the corners.
      for (unsigned int s = 0; s < n_sides; ++s)
        switch (types[s])
          {
            case Type::no_slip:
              VectorTools::interpolate_boundary_values(
                dof_handler,
                s,
                Functions::ZeroFunction<dim>(dim),
                constraints);
              break;
            case Type::velocity:
              {
                ScaledFunction<dim> g(*velocity_functions[s],
                                      length_scale,
                                      time_scale,
                                      velocity_scale);
                g.set_time(time);
                VectorTools::interpolate_boundary_values(dof_handler,
                                                         s,
                                                         g,
                                                         constraints);
                break;
              }
            case Type::poiseuille:
              VectorTools::interpolate_boundary_values(
                dof_handler,
                s,
                PoiseuilleInflow<dim>(height, ramp(time)),
                constraints);
              break;
            default:
              break;
          }
      for (const unsigned int d : periodic_directions())
        DoFTools::make_periodicity_constraints(dof_handler,
                                               2 * d,
                                               2 * d + 1,
                                               d,
                                               constraints);
    }



    template <int dim>
    void
    BoundaryConditions<dim>::make_pressure_constraints(
      const DoFHandler<dim>     &dof_handler,
      AffineConstraints<double> &constraints) const
    {
      for (const auto id : open_sides())
        VectorTools::interpolate_boundary_values(dof_handler,
                                                 id,
                                                 Functions::ZeroFunction<dim>(),
                                                 constraints);
      for (const unsigned int d : periodic_directions())
        DoFTools::make_periodicity_constraints(dof_handler,
                                               2 * d,
                                               2 * d + 1,
                                               d,
                                               constraints);
    }

    template class BoundaryConditions<2>;
    template class BoundaryConditions<3>;
  } // namespace flow
} // namespace cellfront
