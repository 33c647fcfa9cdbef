#include <cellfront/core/error_message.h>
#include <cellfront/core/simulation_control.h>
#include <cellfront/core/units.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cmath>
#include <sstream>

namespace cellfront
{
  using namespace dealii;

  SimulationControl::SimulationControl()
    : ParameterAcceptor("/simulation control")
  {
    add_parameter("start time", start_time, "Start time [s or -].");
    add_parameter("end time",
                  end_time,
                  "End time [s or -]. With a steady state tolerance the run "
                  "may stop earlier.");
    add_parameter(
      "time step",
      time_step,
      "auto: before every step, the largest step that the stability "
      "estimates allow (membrane stiffness and CFL, below), growing by at "
      "most 'maximum growth' per step. A number [s or -]: that constant "
      "step, shortened so that the run ends at the end time. Either way BDF2 "
      "with variable-step coefficients (BDF1 at the first step), and a step "
      "that fails a stability check is retried at half the size.",
      this->prm,
      Patterns::Anything());
    add_parameter("maximum time step",
                  maximum_time_step,
                  "With 'time step = auto': an upper bound [s or -] (0: none).",
                  this->prm,
                  Patterns::Double(0));
    add_parameter("maximum growth",
                  maximum_growth,
                  "With 'time step = auto': the largest ratio of a step to "
                  "the one before (variable-step BDF2 is zero-stable below "
                  "1 + sqrt(2)).",
                  this->prm,
                  Patterns::Double(1, 2.4));
    add_parameter("maximum retries",
                  maximum_retries,
                  "A step that fails a stability check (a tangled front, an "
                  "area change beyond the limit, a non-finite value, a solver "
                  "failure) is repeated from the last good state at half the "
                  "step, at most this many times, before the run stops.",
                  this->prm,
                  Patterns::Integer(0, 20));
    add_parameter(
      "membrane stability constant",
      membrane_stability,
      "With 'time step = auto': c in dt <= c mu h / max dT/deps, the explicit "
      "membrane force's limit (mu: mean viscosity of plasma and cytoplasm, "
      "h: finest cell, dT/deps: the stiffest membrane segment at its current "
      "stretch). 9.6 is the largest stable value measured for the capsule in "
      "shear (doc/capsule_shear.md, 'Largest stable time step': dt k = 3.2 G "
      "h at the small-strain modulus 3 Eh); the detachment scene is stable "
      "at 9.6 too, but its t_c moves by 2% there and by less than 0.2% at 8 "
      "(doc/benchmarks/time_step.md).",
      this->prm,
      Patterns::Double(0.01, 100));
    add_parameter("semi-implicit membrane stability constant",
                  semi_implicit_membrane_stability,
                  "The same as 'membrane stability constant', with 'front "
                  "coupling/membrane force = semi-implicit' (doc/benchmarks/"
                  "time_step.md, 'Semi-implicit membrane force').",
                  this->prm,
                  Patterns::Double(0.01, 1000));
    add_parameter(
      "bond stability constant",
      bond_stability,
      "With 'time step = auto' and bonds: c_b in dt <= c_b mu0 / k_max, the "
      "explicit bond force's limit (k_max: the largest stiffness of a bonded "
      "cluster, per unit depth; mu0: plasma). 0 disables it. Measured "
      "(doc/benchmarks/time_step.md): the cluster forces oscillate above "
      "c_b = 6.1 with 90 microvilli, d = 11 um and the small-strain modulus, "
      "and above about 10 with "
      "60 microvilli, d = 5 um and Eq. 12's modulus; 4.5 keeps a margin of "
      "1.35 below the lower. In 3D a cluster is a point spring spread over "
      "the finest cells h: dt <= c_b mu0 h / k_max (k_max in N/m); there the "
      "forces oscillate at 36 and blow up at 72 (prm/detachment_3d.prm, "
      "doc/detachment_3d.md).",
      this->prm,
      Patterns::Double(0, 1000));
    add_parameter(
      "semi-implicit bond step factor",
      semi_implicit_bond_step_factor,
      "With 'time step = auto' and 'front coupling/semi-implicit bonds': "
      "the bonds' bound is this factor times the explicit bonds' bound of "
      "'bond stability constant'. The springs remove the bonds' stability "
      "limit but not their first-order time error, which this keeps in "
      "check: in 3D the first rupture comes about 0.5% later per us of step "
      "(1.7% at the explicit bonds' step of the scene at kappa = 2e-18 J, "
      "3.7% at twice it; doc/detachment_3d.md, 'Semi-implicit bonds in 3D'). "
      "0: no bound from the bonds.",
      this->prm,
      Patterns::Double(0, 1000));
    add_parameter(
      "bending stability constant",
      bending_stability,
      "With 'time step = auto' and a bending rigidity in 3D: c in dt <= c "
      "mu0 h l^2 / kappa, the explicit bending force's limit (h: the finest "
      "cell, l: the shortest edge of the membrane now). 0 disables it. "
      "Measured on a capsule with bending alone (doc/detachment_3d.md, "
      "'Bending in 3D'): with this bound the energy balance holds to 1e-5 "
      "up to c = 3 and to 2e-4 at 4, D12 changes by less than 1% from c = 1 "
      "to 4; at fixed steps it failed 1e-3 from c = 3.7 (with l the shortest "
      "edge) and runs stopped at 18.",
      this->prm,
      Patterns::Double(0, 1000));
    add_parameter("maximum CFL",
                  maximum_cfl,
                  "With 'time step = auto': dt <= this h / max |u| (the "
                  "explicit convection).",
                  this->prm,
                  Patterns::Double(0.01, 10));
    add_parameter("steady state tolerance",
                  steady_state_tolerance,
                  "Stop when ||u^{n+1}-u^n||_L2 / (dt ||u^{n+1}||_L2), in "
                  "solver units, falls below this value. 0 disables the test.",
                  this->prm,
                  Patterns::Double(0));
    add_parameter("progress interval",
                  progress_interval,
                  "Print a progress line every this many steps (0: never).",
                  this->prm,
                  Patterns::Integer(0));
    add_parameter("output interval",
                  output_interval,
                  "Write ParaView output every this many steps, and at the "
                  "last step (0: never).",
                  this->prm,
                  Patterns::Integer(0));
    add_parameter(
      "output directory",
      output_directory,
      "Folder of every output file (relative: to the working directory). "
      "When the scene writes output (it has cells, or an output interval), "
      "the folder is created before the mesh is built, checked to be "
      "writable, and the files an earlier run of this program left there "
      "are removed: summary.json, cells.csv, membrane-NNNNN.csv, fronts.h5, "
      "fronts.pvd, "
      "fronts-NNNNN.vtp, and the output name's .pvd, .pvtu and .vtu files "
      "(with -cycleNN and -last-good); a line says how many (at verbosity "
      "normal). Other files are never touched.");
    add_parameter("output name", output_name, "Base name of output files.");
    add_parameter("stop after detachment",
                  stop_after_detachment,
                  "With adhesion: stop this long [s or -] after every cell "
                  "has lost its last bond (0: run to the end time).",
                  this->prm,
                  Patterns::Double(0));
    add_parameter("verbosity",
                  verbosity,
                  "quiet: only results (as tests want them); normal: also "
                  "progress lines, run statistics and timings.",
                  this->prm,
                  Patterns::Selection("quiet|normal"));

    parse_parameters_call_back.connect([this]() {
      const auto str = [](const double x) {
        std::ostringstream s;
        s << x;
        return s.str();
      };
      AssertThrow(std::isfinite(start_time) && std::isfinite(end_time)
                    && end_time > start_time,
                  ExcMessage("simulation control/end time (" + str(end_time)
                             + ") must be finite and greater than start time ("
                             + str(start_time) + ")."));
      if (automatic_time_step())
        return;
      const double dt = fixed_time_step();
      // The step count must fit the step counter (and a run of more steps
      // than this is a mistake, not a plan).
      const double steps = (end_time - start_time) / dt;
      AssertThrow(std::isfinite(steps) && steps <= 1e9,
                  ExcMessage("simulation control/time step (" + str(dt)
                             + ") gives (end time - start time) / time step = "
                             + str(steps)
                             + " steps; the allowed range is at most 1e9."));
    });
  }


  double
  SimulationControl::fixed_time_step() const
  {
    std::size_t end = 0;
    double      dt  = 0.;
    bool        ok  = true;
    try
      {
        dt = std::stod(time_step, &end);
      }
    catch (const std::exception &)
      {
        ok = false;
      }
    ok = ok && time_step.find_first_not_of(" \t", end) == std::string::npos
         && std::isfinite(dt) && dt > 0;
    AssertThrow(ok,
                ExcMessage("simulation control/time step = '" + time_step
                           + "': the allowed values are 'auto' or a positive "
                             "finite number [s or -]."));
    return dt;
  }



  void
  SimulationControl::check(const Units &units) const
  {
    // Times in solver units.
    const double t0 = start_time / units.time_scale;
    const double t1 = end_time / units.time_scale;
    AssertThrow(std::isfinite(t0) && std::isfinite(t1),
                ExcMessage("simulation control/start time = '"
                           + value_text(start_time) + "', end time = '"
                           + value_text(end_time) + "': give " + value_text(t0)
                           + " and " + value_text(t1) + " in solver units ("
                           + units.time_unit() + "); both must be finite."));
    // A step below 1e-12 of the largest time cannot advance t in double
    // precision with any margin.
    const double smallest_step
      = 1e-12 * std::max({1., std::abs(t0), std::abs(t1)});
    if (!automatic_time_step())
      {
        const double dt = fixed_time_step() / units.time_scale;
        AssertThrow(
          dt >= smallest_step,
          ExcMessage("simulation control/time step = '" + time_step + "': is "
                     + value_text(dt) + " in solver units (" + units.time_unit()
                     + "); the allowed range is at least 1e-12 "
                       "max(1, |start time|, |end time|) = "
                     + value_text(smallest_step) + " in solver units."));
      }
    if (maximum_time_step > 0)
      {
        const double dt = maximum_time_step / units.time_scale;
        AssertThrow(std::isfinite(dt) && dt >= smallest_step,
                    ExcMessage("simulation control/maximum time step = '"
                               + value_text(maximum_time_step) + "': is "
                               + value_text(dt)
                               + " in solver units; the allowed "
                                 "range is 0 (none) or ["
                               + value_text(smallest_step)
                               + ", finite) in solver units."));
      }
    AssertThrow(std::isfinite(stop_after_detachment / units.time_scale),
                ExcMessage("simulation control/stop after detachment = '"
                           + value_text(stop_after_detachment)
                           + "': must be finite in solver units."));
    AssertThrow(!output_name.empty()
                  && output_name.find('/') == std::string::npos,
                ExcMessage("simulation control/output name = '" + output_name
                           + "': must be a non-empty file name without "
                             "'/' (the folder is the output directory)."));
    AssertThrow(!output_directory.empty(),
                ExcMessage("simulation control/output directory = '': "
                           "must not be empty ('.' is the working "
                           "directory)."));
  }
} // namespace cellfront
