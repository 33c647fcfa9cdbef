#include <cellfront/core/simulation_control.h>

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
    add_parameter("time step",
                  time_step,
                  "Time step [s or -]: constant. BDF2, the first step BDF1.",
                  this->prm,
                  Patterns::Double(1e-300));
    add_parameter("steady state tolerance",
                  steady_state_tolerance,
                  "Stop when ||u^{n+1}-u^n||_L2 / (dt ||u^{n+1}||_L2), in "
                  "solver units, falls below this value. 0 disables the test.",
                  this->prm,
                  Patterns::Double(0));
    add_parameter("progress interval",
                  progress_interval,
                  "Print a progress line every this many steps (0: never).");
    add_parameter("output interval",
                  output_interval,
                  "Write ParaView output every this many steps, and at the "
                  "last step (0: never).");
    add_parameter("output directory", output_directory);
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
      // The step count must fit the step counter (and a run of more steps
      // than this is a mistake, not a plan).
      const double steps = (end_time - start_time) / time_step;
      AssertThrow(std::isfinite(steps) && steps <= 1e9,
                  ExcMessage("simulation control/time step (" + str(time_step)
                             + ") gives (end time - start time) / time step = "
                             + str(steps)
                             + " steps; the allowed range is at most 1e9."));
    });
  }
} // namespace cellfront
