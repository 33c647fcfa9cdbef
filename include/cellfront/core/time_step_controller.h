#pragma once

#include <cellfront/core/simulation_control.h>
#include <cellfront/core/units.h>

namespace cellfront
{
  /**
   * Picks the time step of every step (solver units). 'simulation
   * control/time step' a number: constant, shortened uniformly so that the
   * run ends exactly at the end time (time-convergence studies halve it per
   * cycle). 'auto': the stability limit that the scene estimates before each
   * step (membrane stiffness, CFL; the constants of the estimates hold the
   * safety), changed in few jumps (each change costs a new momentum matrix
   * and preconditioner): it shrinks to 0.9 of the limit when the limit falls
   * below it (by more than round-off), and grows by 'maximum growth' once the
   * limit allows that much (variable-step BDF2 stays zero-stable below 1 + sqrt
   * 2); never above 'maximum time step'. Either way a step that fails a
   * stability check is retried at half the size, up to 'maximum retries' times,
   * and the run goes on from there.
   */
  class TimeStepController
  {
  public:
    /// `halvings`: halve a constant step this many times (time studies).
    TimeStepController(const SimulationControl &control,
                       const Units             &units,
                       const unsigned int       halvings = 0);

    bool
    automatic() const
    {
      return is_automatic;
    }

    /// The step from the current time, given the stability limit (ignored
    /// with a constant step; +inf where nothing limits).
    double
    next(const double stability_limit);

    /// The step just tried failed: the smaller step to try it again with.
    /// Throws (with `reason`) when the retries are used up.
    double
    retry(const std::string &reason);

    /// The step tried last succeeded: advance the clock.
    void
    accept();

    bool
    finished() const;

    double
    time() const
    {
      return t;
    }
    double
    last_step() const
    {
      return dt;
    }
    unsigned int
    steps() const
    {
      return n_accepted;
    }
    unsigned int
    retries() const
    {
      return n_retries;
    }
    /// Steps of a constant-step run (0 with 'auto').
    unsigned int
    planned_steps() const
    {
      return n_planned;
    }

    /// Read or write the clock: time, last step, counts (checkpoints:
    /// cellfront/core/archive.h). The end time and the planned steps are
    /// the scene's, so that a run resumed with a later end time goes on to
    /// it; a constant step keeps the scene's length too, unless a retry had
    /// shortened it.
    template <class Archive>
    void
    serialize(Archive &ar)
    {
      double last = dt, fixed = fixed_step;
      ar(t, last, fixed, n_accepted, n_retries);
      if (!Archive::is_loading || is_automatic || n_retries > 0)
        {
          dt         = last;
          fixed_step = fixed;
        }
    }

    /// A limit below the step by less than this (relative) leaves the
    /// step unchanged: round-off of the limit's sums must not move it.
    static constexpr double limit_tolerance = 1e-6;

  private:
    const bool   is_automatic;
    const double t0, t1;
    double       t          = 0.;
    double       dt         = 0.;
    double       fixed_step = 0.;
    unsigned int n_planned = 0, n_accepted = 0, n_retries = 0;
    unsigned int retries_this_step = 0;
    double       maximum_step, growth;
    unsigned int maximum_retries;
  };
} // namespace cellfront
