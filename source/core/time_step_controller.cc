#include <cellfront/core/time_step_controller.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

namespace cellfront
{
  using namespace dealii;

  TimeStepController::TimeStepController(const SimulationControl &control,
                                         const Units             &units,
                                         const unsigned int       halvings)
    : is_automatic(control.automatic_time_step())
    , t0(control.start_time / units.time_scale)
    , t1(control.end_time / units.time_scale)
    , t(t0)
    , maximum_step(control.maximum_time_step > 0 ?
                     control.maximum_time_step / units.time_scale :
                     std::numeric_limits<double>::infinity())
    , growth(control.maximum_growth)
    , maximum_retries(control.maximum_retries)
  {
    if (!is_automatic)
      {
        // A constant step that ends exactly at the end time.
        const double step = control.fixed_time_step() / units.time_scale
                            / std::pow(2., halvings);
        n_planned = static_cast<unsigned int>(
          std::max(1., std::ceil((t1 - t0) / step - 1e-8)));
        dt         = (t1 - t0) / n_planned;
        fixed_step = dt;
      }
  }



  double
  TimeStepController::next(const double stability_limit)
  {
    retries_this_step = 0;
    if (!is_automatic && n_retries == 0)
      return dt;
    double step = fixed_step;
    if (is_automatic)
      {
        AssertThrow(stability_limit > 0 && !std::isnan(stability_limit),
                    ExcMessage("the time-step estimate is not positive ("
                               + std::to_string(stability_limit) + ")."));
        const double target = std::min(stability_limit, maximum_step);
        step                = target;
        // Change the step in few, larger jumps: every change costs a new
        // momentum matrix and preconditioner. Shrink below the target with
        // a margin, so that a slowly falling limit does not shrink it every
        // step; grow only once the limit allows 'maximum growth'.
        if (n_accepted > 0)
          {
            // A limit below the step by less than a relative 1e-6 keeps
            // it: the limits are maxima of sums over the membranes and the
            // bonds, whose order (the partition, the build) moves them by
            // about 1e-12, and a flip on that would cost 10% of the steps
            // and make the step sequence, and so the run, depend on it.
            if (target < (1. - limit_tolerance) * dt)
              step = 0.9 * target;
            else if (target >= growth * dt)
              step = growth * dt;
            else
              step = dt;
          }
      }
    // End exactly at the end time, without a sliver of a last step.
    const double left = t1 - t;
    if (step >= left)
      step = left;
    else if (step > 0.5 * left)
      step = 0.5 * left;
    dt = step;
    return dt;
  }



  double
  TimeStepController::retry(const std::string &reason)
  {
    AssertThrow(retries_this_step < maximum_retries,
                ExcMessage(reason + " (after "
                           + std::to_string(retries_this_step)
                           + " retries at half the step: simulation "
                             "control/maximum retries = "
                           + std::to_string(maximum_retries) + ")"));
    ++retries_this_step;
    ++n_retries;
    dt *= 0.5;
    // A constant-step run goes on at the halved step.
    fixed_step = dt;
    return dt;
  }



  void
  TimeStepController::accept()
  {
    t += dt;
    ++n_accepted;
  }



  bool
  TimeStepController::finished() const
  {
    if (!is_automatic && n_retries == 0)
      return n_accepted >= n_planned;
    return t >= t1 - 1e-12 * std::abs(t1 - t0);
  }
} // namespace cellfront
