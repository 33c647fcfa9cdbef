// The automatic time step (cellfront/core/time_step_controller.h). The step
// follows the stability limit in few jumps: it shrinks to 0.9 of the limit
// when the limit falls below it, grows by 'maximum growth' once the limit
// allows that much, and lands exactly on the end time. A limit that moves
// only by round-off (the order of its sums: the partition, the build) must
// leave the step alone: two runs whose limits differ by 1e-12 take the same
// steps. A step that fails is retried at half the size, and the retries end
// with an error naming the parameter.
#include <cellfront/core/simulation_control.h>
#include <cellfront/core/time_step_controller.h>
#include <cellfront/core/units.h>

#include <cmath>
#include <iostream>
#include <string>
#include <vector>

#include "tests.h"

using namespace cellfront;

using cellfront_tests::check;
using cellfront_tests::sci;

namespace
{
  /// The steps to the end time under `limits` (the last one repeated).
  std::vector<double>
  steps_under(const SimulationControl   &control,
              const Units               &units,
              const std::vector<double> &limits)
  {
    TimeStepController  clock(control, units);
    std::vector<double> steps;
    while (!clock.finished())
      {
        const double limit
          = limits[std::min<std::size_t>(steps.size(), limits.size() - 1)];
        steps.push_back(clock.next(limit));
        clock.accept();
      }
    return steps;
  }
} // namespace

int
main()
{
  Units units;
  units.time_scale = 1.;
  SimulationControl control;
  control.end_time       = 1.;
  control.time_step      = "auto";
  control.maximum_growth = 1.2;

  bool ok = true;

  {
    TimeStepController clock(control, units);
    const double       first = clock.next(0.01);
    clock.accept();
    // The limit at step 2 below the first step by 3e-12 (relative), as two
    // partitions of the 3D scene gave it: the step stays.
    const double second = clock.next(0.01 * (1. - 3e-12));
    clock.accept();
    std::cout << "first step " << sci(first, 4) << ", second " << sci(second, 4)
              << std::endl;
    ok
      &= check("a limit 3e-12 below the step keeps it (" + sci(second, 4) + ")",
               second == first);
    // A limit that falls by 1e-3 is a real change: 0.9 of the new limit.
    const double limit = 0.01 * (1. - 1e-3);
    const double third = clock.next(limit);
    clock.accept();
    ok &= check("a limit 1e-3 below the step shrinks it to 0.9 of the limit ("
                  + sci(third / limit, 4) + ")",
                std::abs(third / limit - 0.9) < 1e-12);
    // Above the step but below 'maximum growth' times it: unchanged; at
    // 1.3 times: grown by 1.2.
    const double fourth = clock.next(1.1 * third);
    clock.accept();
    const double fifth = clock.next(1.3 * fourth);
    clock.accept();
    ok &= check("a limit 1.1 times the step keeps it (" + sci(fourth / third, 4)
                  + ")",
                fourth == third);
    ok &= check("a limit 1.3 times the step grows it by 1.2 ("
                  + sci(fifth / fourth, 4) + ")",
                std::abs(fifth / fourth - 1.2) < 1e-12);
  }

  {
    // Two runs whose stationary limit differs by round-off of either sign at
    // every step take the same steps, as many as the limit alone gives.
    std::vector<double> clean(200, 0.01), noisy(200, 0.01);
    for (unsigned int n = 0; n < noisy.size(); ++n)
      noisy[n] *= 1. + ((n * 7919) % 3 == 0 ? -1. : 1.) * 2e-12 * (n % 5);
    const std::vector<double> a = steps_under(control, units, clean);
    const std::vector<double> b = steps_under(control, units, noisy);
    std::cout << "steps to the end: " << a.size() << " and " << b.size()
              << std::endl;
    ok &= check("round-off in the limit leaves the step sequence unchanged ("
                  + std::to_string(b.size()) + " steps)",
                a == b && a.size() == 100);
  }

  {
    // A constant limit of 0.3 to t = 1: 0.3, 0.3, then the remaining 0.4 in
    // two equal steps rather than 0.3 and a sliver of 0.1.
    const std::vector<double> steps = steps_under(control, units, {0.3});
    double                    t     = 0.;
    std::cout << "steps under a limit of 0.3:";
    for (const double dt : steps)
      {
        std::cout << ' ' << sci(dt, 4);
        t += dt;
      }
    std::cout << std::endl;
    ok &= check("the last steps split the rest evenly and end at t = 1 ("
                  + sci(t, 4) + ")",
                steps.size() == 4 && std::abs(steps[3] - 0.2) < 1e-14
                  && std::abs(t - 1.) < 1e-14);
  }

  {
    control.maximum_retries = 2;
    TimeStepController clock(control, units);
    const double       dt     = clock.next(0.01);
    const double       first  = clock.retry("unstable");
    const double       second = clock.retry("unstable");
    ok &= check("a retry halves the step (" + sci(first / dt, 4) + ", "
                  + sci(second / dt, 4) + ")",
                first == 0.5 * dt && second == 0.25 * dt);
    std::string message;
    try
      {
        clock.retry("the step grew without bound");
      }
    catch (const std::exception &error)
      {
        message = error.what();
      }
    const bool named = message.find("maximum retries = 2") != std::string::npos;
    ok &= check(std::string("the third retry stops, naming the parameter (")
                  + (named ? "maximum retries = 2" : "not named") + ")",
                named
                  && message.find("the step grew without bound")
                       != std::string::npos);
  }

  std::cout << (ok ? "OK" : "FAILED") << std::endl;
  return ok ? 0 : 1;
}
