// Variable time steps in the projection solver. The manufactured solution of
// prm/verification/mms_time.prm (rho = mu = 1, explicit convection,
// rotational pressure update, the same 8 x 8 Q2/Q1 mesh),
//   u = cos(t) (x^2, -2 x y),  p = cos(t) (x + y - 1),
// lies in the discrete spaces, so the errors at t = 1 are those of the time
// discretization. It is integrated with a constant step (the errors are
// those of tests/mms_time), with steps varying smoothly by a factor 3
// (dt_n ~ dt (1 + 0.5 sin(2 pi t))), and with steps alternating between
// 2/3 dt and 4/3 dt (step ratio 2, then 1/2). With the variable-step BDF2
// coefficients, extrapolation and pressure predictor all three converge
// alike: velocity near rate 2, pressure near 3/2. (The constant-step
// coefficients on the same sequences: the smooth one falls to rate 1 in the
// pressure at once and in the velocity for small dt, the alternating one
// blows up.)
// Then save_state()/restore_state(): one step of dt, undone, redone as two
// steps of dt/2 must give what a run that took the two half steps in the
// first place gives, and a state does not survive a mesh change.
#include <cellfront/core/channel_mesh.h>
#include <cellfront/core/units.h>
#include <cellfront/flow/boundary_conditions.h>
#include <cellfront/flow/flow_parameters.h>
#include <cellfront/flow/material_model.h>
#include <cellfront/flow/navier_stokes_projection.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_acceptor.h>
#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/numerics/vector_tools.h>

#include <cmath>
#include <cstdio>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include "flow_setup.h"
#include "tests.h"

using namespace dealii;
using namespace cellfront;

using cellfront_tests::check;
using cellfront_tests::sci;

namespace
{
  const char *parameters = R"(
subsection units
  set system = dimensionless
end
subsection mesh
  set channel length            = 1
  set channel height            = 1
  set coarse cell size          = 0.125
  set initial global refinement = 0
end
subsection boundary conditions
  subsection inlet
    set type = velocity
    subsection velocity
      set Function expression = cos(t)*x*x; -2*cos(t)*x*y
    end
  end
  subsection outlet
    set type = velocity
    subsection velocity
      set Function expression = cos(t)*x*x; -2*cos(t)*x*y
    end
  end
  subsection bottom
    set type = velocity
    subsection velocity
      set Function expression = cos(t)*x*x; -2*cos(t)*x*y
    end
  end
  subsection top
    set type = velocity
    subsection velocity
      set Function expression = cos(t)*x*x; -2*cos(t)*x*y
    end
  end
end
subsection flow solver
  set convection              = explicit
  set pressure update         = rotational
  set use body force          = true
  set linear solver tolerance = 1e-12
end
)";

  class ExactVelocity : public Function<2>
  {
  public:
    ExactVelocity()
      : Function<2>(2)
    {}
    double
    value(const Point<2> &p, const unsigned int c) const override
    {
      const double ct = std::cos(this->get_time());
      return c == 0 ? ct * p[0] * p[0] : -2. * ct * p[0] * p[1];
    }
  };

  class ExactPressure : public Function<2>
  {
  public:
    double
    value(const Point<2> &p, const unsigned int) const override
    {
      return std::cos(this->get_time()) * (p[0] + p[1] - 1.);
    }
  };

  // rho (u_t + u.grad u) - div(2 mu eps(u)) + grad p for the solution above.
  class BodyForce : public Function<2>
  {
  public:
    BodyForce()
      : Function<2>(2)
    {}
    double
    value(const Point<2> &p, const unsigned int c) const override
    {
      const double t = this->get_time(), x = p[0], y = p[1];
      const double ct = std::cos(t), st = std::sin(t);
      return c == 0 ? 2. * x * x * x * ct * ct - x * x * st - ct :
                      2. * x * x * y * ct * ct + 2. * x * y * st + ct;
    }
  };

  struct Setup : cellfront_tests::FlowSetup
  {
    Setup()
      : FlowSetup(parameters)
    {}
  };

  // A solver on its own mesh, at the initial condition t = 0.
  struct Run
  {
    parallel::distributed::Triangulation<2> triangulation;
    TimerOutput                             timer;
    BodyForce                               force;
    flow::NavierStokesProjection<2>         solver;

    explicit Run(const Setup &setup)
      : triangulation(MPI_COMM_WORLD)
      , timer(MPI_COMM_WORLD,
              std::cout,
              TimerOutput::never,
              TimerOutput::wall_times)
      , solver(triangulation,
               setup.flow_parameters,
               setup.boundary_conditions,
               setup.material,
               &force,
               timer)
    {
      setup.mesh.create(triangulation, setup.units, {}, 0);
      solver.setup_dofs();
      ExactVelocity u0;
      ExactPressure p0;
      solver.set_initial_conditions(u0, p0, 0.);
    }

    double
    velocity_error()
    {
      ExactVelocity exact;
      exact.set_time(solver.time());
      return error(solver.velocity_dof_handler(), solver.velocity(), exact);
    }

    // Changes the pressure's mean: call last.
    double
    pressure_error()
    {
      ExactPressure exact;
      exact.set_time(solver.time());
      solver.match_pressure_mean(exact);
      return error(solver.pressure_dof_handler(), solver.pressure(), exact);
    }

  private:
    double
    error(const DoFHandler<2>                               &dofs,
          const flow::NavierStokesProjection<2>::VectorType &v,
          const Function<2>                                 &exact) const
    {
      Vector<float> cellwise(triangulation.n_active_cells());
      VectorTools::integrate_difference(dofs,
                                        v,
                                        exact,
                                        cellwise,
                                        QGauss<2>(dofs.get_fe().degree + 2),
                                        VectorTools::L2_norm);
      return VectorTools::compute_global_error(triangulation,
                                               cellwise,
                                               VectorTools::L2_norm);
    }
  };

  std::string
  fixed(const double x, const int digits)
  {
    char s[64];
    std::snprintf(s, sizeof(s), "%.*f", digits, x);
    return s;
  }

  // max |a - b| / max |b| over the dofs.
  double
  relative_difference(const flow::NavierStokesProjection<2>::VectorType &a,
                      const flow::NavierStokesProjection<2>::VectorType &b)
  {
    double difference = 0, size = 0;
    for (const auto i : b.locally_owned_elements())
      {
        difference = std::max(difference, std::abs(a(i) - b(i)));
        size       = std::max(size, std::abs(b(i)));
      }
    difference = Utilities::MPI::max(difference, MPI_COMM_WORLD);
    size       = Utilities::MPI::max(size, MPI_COMM_WORLD);
    return difference / std::max(size, 1e-300);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  bool                             ok = true;
  Setup                            setup;

  // Step sequences on [0, 1] with N steps: t_n = g(n / N).
  const double T = 1.;
  struct Sequence
  {
    std::string                   name;
    std::function<double(double)> g;
  };
  const std::vector<Sequence> sequences
    = {{"constant",
        [](const double s) {
          return s;
        }},
       {"smooth (dt_n ~ dt (1 + 0.5 sin(2 pi t)))",
        [](const double s) {
          return s + 0.5 / (2. * M_PI) * (1. - std::cos(2. * M_PI * s));
        }},
       // Even N: the pairs (2/3 dt, 4/3 dt) end at the end time.
       {"alternating (2/3 dt, 4/3 dt)", nullptr}};
  const std::vector<unsigned int> n_steps = {20, 40, 80, 160};

  for (const auto &sequence : sequences)
    {
      std::cout << "time steps: " << sequence.name << std::endl
                << "   N   max dt/min dt  velocity L2  rate  pressure L2  rate"
                << std::endl;
      double last_u = 0, last_p = 0, last_rate = 0, last_pressure_rate = 0;
      for (const unsigned int N : n_steps)
        {
          std::vector<double> t(N + 1);
          for (unsigned int n = 0; n <= N; ++n)
            t[n] = sequence.g ?
                     T * sequence.g(1. * n / N) :
                     T / N * (2. * (n / 2) + (n % 2 == 1 ? 2. / 3. : 0.));
          t[N] = T;
          Run    run(setup);
          double dt_max = 0, dt_min = T;
          for (unsigned int n = 1; n <= N; ++n)
            {
              const double dt = t[n] - t[n - 1];
              dt_max          = std::max(dt_max, dt);
              dt_min          = std::min(dt_min, dt);
              run.solver.advance(dt);
            }
          const double e_u    = run.velocity_error();
          const double e_p    = run.pressure_error();
          std::string  rate_u = "   -", rate_p = "   -";
          if (last_u > 0)
            {
              last_rate          = std::log2(last_u / e_u);
              rate_u             = fixed(last_rate, 1);
              last_pressure_rate = std::log2(last_p / e_p);
              rate_p             = fixed(last_pressure_rate, 1);
            }
          char line[256];
          std::snprintf(line,
                        sizeof(line),
                        "%4u   %13.2f  %11s  %4s  %11s  %4s",
                        N,
                        dt_max / dt_min,
                        sci(e_u).c_str(),
                        rate_u.c_str(),
                        sci(e_p).c_str(),
                        rate_p.c_str());
          std::cout << line << std::endl;
          last_u = e_u;
          last_p = e_p;
        }
      ok &= check("velocity L2 rate " + fixed(last_rate, 1) + " >= 1.75",
                  last_rate >= 1.75);
      ok &= check("pressure L2 rate " + fixed(last_pressure_rate, 1)
                    + " >= 1.25",
                  last_pressure_rate >= 1.25);
    }

  // Retry a step at half size. Run a: K steps of dt, save, a step of dt,
  // restore, two steps of dt/2. Run b: K steps of dt, two steps of dt/2.
  {
    const double       dt = 0.05;
    const unsigned int K  = 4;
    Run                a(setup), b(setup);
    for (unsigned int n = 0; n < K; ++n)
      {
        a.solver.advance(dt);
        b.solver.advance(dt);
      }
    const auto state = a.solver.save_state();
    a.solver.advance(dt);
    const double full_step_time = a.solver.time();
    a.solver.restore_state(state);
    ok
      &= check("restore: time, step number and previous step restored",
               a.solver.time() == b.solver.time() && a.solver.step_number() == K
                 && a.solver.previous_time_step() == dt
                 && full_step_time > a.solver.time());
    for (unsigned int n = 0; n < 2; ++n)
      {
        a.solver.advance(dt / 2);
        b.solver.advance(dt / 2);
      }
    const double du
      = relative_difference(a.solver.velocity(), b.solver.velocity());
    const double dp
      = relative_difference(a.solver.pressure(), b.solver.pressure());
    ok &= check("retried half steps agree with a fresh run (1e-12)",
                du < 1e-12 && dp < 1e-12 && a.solver.time() == b.solver.time()
                  && a.solver.step_number() == b.solver.step_number()
                  && a.solver.previous_time_step() == dt / 2);
    std::cout << "after the retry at t = " << fixed(a.solver.time(), 3)
              << ": velocity L2 error " << sci(a.velocity_error()) << std::endl;

    // A state does not survive a mesh change.
    const auto stale = a.solver.save_state();
    for (const auto &cell : a.triangulation.active_cell_iterators())
      cell->set_refine_flag();
    a.triangulation.prepare_coarsening_and_refinement();
    a.solver.prepare_for_mesh_change();
    a.triangulation.execute_coarsening_and_refinement();
    a.solver.finish_mesh_change();
    bool threw = false;
    try
      {
        a.solver.restore_state(stale);
      }
    catch (const std::exception &e)
      {
        threw = std::string(e.what()).find("mesh that has changed")
                != std::string::npos;
      }
    ok &= check("restore after a mesh change throws", threw);
  }

  std::cout << (ok ? "all checks passed" : "SOME CHECKS FAILED") << std::endl;
  return ok ? 0 : 1;
}
