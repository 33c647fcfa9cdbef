#include <cellfront/core/convergence_study.h>

#include <cmath>
#include <cstdio>

namespace cellfront
{
  using namespace dealii;

  ConvergenceStudy::ConvergenceStudy()
    : ParameterAcceptor("/convergence study")
    , velocity_table(std::vector<std::string>(2, "u"),
                     {{VectorTools::L2_norm, VectorTools::Linfty_norm}})
    , pressure_table({"p"}, {{VectorTools::L2_norm, VectorTools::Linfty_norm}})
  {
    add_parameter("number of cycles",
                  n_cycles,
                  "1: a single run. More: a convergence study.",
                  this->prm,
                  Patterns::Integer(1, 12));
    add_parameter("refine",
                  refine,
                  "space: one more global refinement per cycle. time: half "
                  "the time step per cycle.",
                  this->prm,
                  Patterns::Selection("space|time"));
    add_parameter("compute errors",
                  compute_errors,
                  "Compute errors against the exact solution also for a "
                  "single run.");
    add_parameter("report mesh size",
                  report_mesh_size,
                  "Print cells and dofs in the table. Tests of adaptive runs "
                  "whose indicator is round-off (exact solutions) turn this "
                  "off: their meshes differ between machines.");
    add_parameter("expected velocity rate",
                  expected_velocity_rate,
                  "Expected L2 rate of the velocity (0: no check).",
                  this->prm,
                  Patterns::Double(0));
    add_parameter("expected pressure rate",
                  expected_pressure_rate,
                  "Expected L2 rate of the pressure (0: no check).",
                  this->prm,
                  Patterns::Double(0));
    add_parameter("maximum velocity error",
                  maximum_velocity_error,
                  "Bound on the last run's velocity L2 error in solver units, "
                  "for solutions the discretization reproduces exactly "
                  "(0: no check).",
                  this->prm,
                  Patterns::Double(0));
    add_parameter("maximum pressure error",
                  maximum_pressure_error,
                  "The same for the pressure (0: no check).",
                  this->prm,
                  Patterns::Double(0));
    add_parameter("rate tolerance",
                  rate_tolerance,
                  "The last cycle's rate must be at least the expected rate "
                  "minus this tolerance.",
                  this->prm,
                  Patterns::Double(0));
  }



  void
  ConvergenceStudy::declare_parameters(ParameterHandler &prm)
  {
    prm.enter_subsection("velocity table");
    velocity_table.add_parameters(prm);
    prm.leave_subsection();
    prm.enter_subsection("pressure table");
    pressure_table.add_parameters(prm);
    prm.leave_subsection();
  }



  bool
  ConvergenceStudy::report(std::ostream &out) const
  {
    char line[256];
    out << "cycle    cells     dofs        dt  velocity L2  rate  pressure L2"
           "  rate\n";
    // An error below its given bound (an exact solution, reproduced to the
    // solver's tolerance) is solver noise: print the bound, not the noise.
    const auto error_text = [](const double error, const double maximum) {
      char text[32];
      if (maximum > 0 && error <= maximum)
        std::snprintf(text, sizeof(text), "<%.1e", maximum);
      else
        std::snprintf(text, sizeof(text), "%.3e", error);
      return std::string(text);
    };
    for (unsigned int i = 0; i < rows.size(); ++i)
      {
        const Row &r = rows[i];
        std::snprintf(
          line,
          sizeof(line),
          "%5u %8u %8u %9.3e %12s",
          i,
          report_mesh_size ? r.cells : 0u,
          report_mesh_size ? r.dofs : 0u,
          r.time_step,
          error_text(r.velocity_error, maximum_velocity_error).c_str());
        out << line;
        if (i > 0)
          std::snprintf(line,
                        sizeof(line),
                        " %5.2f",
                        std::log2(rows[i - 1].velocity_error
                                  / r.velocity_error));
        else
          std::snprintf(line, sizeof(line), "     -");
        out << line;
        std::snprintf(
          line,
          sizeof(line),
          " %12s",
          error_text(r.pressure_error, maximum_pressure_error).c_str());
        out << line;
        if (i > 0)
          std::snprintf(line,
                        sizeof(line),
                        " %5.2f",
                        std::log2(rows[i - 1].pressure_error
                                  / r.pressure_error));
        else
          std::snprintf(line, sizeof(line), "     -");
        out << line << '\n';
      }

    bool       passed = true;
    const auto check  = [&](const char  *name,
                           const double expected,
                           const double previous,
                           const double last) {
      if (expected <= 0. || rows.size() < 2)
        return;
      const double rate = std::log2(previous / last);
      // Theory bounds the error from above, hence the rate from below;
      // pre-asymptotic superconvergence is no failure.
      const bool ok = rate >= expected - rate_tolerance;
      std::snprintf(line,
                    sizeof(line),
                    "check: %s L2 rate %.2f >= %.2f (theory %.2f): %s\n",
                    name,
                    rate,
                    expected - rate_tolerance,
                    expected,
                    ok ? "OK" : "FAILED");
      out << line;
      passed = passed && ok;
    };
    const auto bound
      = [&](const char *name, const double maximum, const double error) {
          if (maximum <= 0. || rows.empty())
            return;
          const bool ok = error <= maximum;
          std::snprintf(line,
                        sizeof(line),
                        "check: %s L2 error %s %.1e: %s\n",
                        name,
                        ok ? "<=" : ">",
                        maximum,
                        ok ? "OK" : "FAILED");
          out << line;
          passed = passed && ok;
        };
    if (!rows.empty())
      {
        bound("velocity", maximum_velocity_error, rows.back().velocity_error);
        bound("pressure", maximum_pressure_error, rows.back().pressure_error);
      }
    if (rows.size() >= 2)
      {
        const Row &a = rows[rows.size() - 2], &b = rows.back();
        check("velocity",
              expected_velocity_rate,
              a.velocity_error,
              b.velocity_error);
        check("pressure",
              expected_pressure_rate,
              a.pressure_error,
              b.pressure_error);
      }
    return passed;
  }
} // namespace cellfront
