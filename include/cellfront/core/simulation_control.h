#pragma once

#include <deal.II/base/parameter_acceptor.h>

#include <string>

namespace cellfront
{
  class Units;

  /**
   * Time stepping, stopping and reporting cadence of a run. Times are in the
   * file's unit system (s in physical mode); Units converts them.
   */
  class SimulationControl : public dealii::ParameterAcceptor
  {
  public:
    SimulationControl();

    double       start_time                       = 0.;
    double       end_time                         = 1.;
    std::string  time_step                        = "auto";
    double       maximum_time_step                = 0.;
    double       maximum_growth                   = 1.2;
    unsigned int maximum_retries                  = 3;
    double       membrane_stability               = 8.;
    double       semi_implicit_membrane_stability = 16.;
    double       bond_stability                   = 4.5;
    double       semi_implicit_bond_step_factor   = 1.;
    double       bending_stability                = 2.;
    double       maximum_cfl                      = 0.5;
    double       steady_state_tolerance           = 0.;
    unsigned int progress_interval                = 10;
    unsigned int output_interval                  = 0;
    std::string  output_directory                 = "output";
    std::string  output_name                      = "solution";
    std::string  verbosity                        = "normal";
    double       stop_after_detachment            = 0.;

    /// True for 'time step = auto'.
    bool
    automatic_time_step() const
    {
      return time_step == "auto";
    }
    /// The constant time step [s or -] (not with 'auto').
    double
    fixed_time_step() const;

    bool
    quiet() const
    {
      return verbosity == "quiet";
    }

    /// Before any work: the times finite in solver units, a time step
    /// (and maximum time step) that can advance t, the output name and
    /// directory usable; throws naming the entry.
    void
    check(const Units &units) const;
  };
} // namespace cellfront
