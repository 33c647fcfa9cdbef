// front::SegmentGrid against Front::signed_distance(): on a wavy closed
// front (a circle with a 5-fold and a 7-fold perturbation, 400 markers) and
// 20000 random points around it, the sign must agree everywhere, the
// distance must be the same (to round-off: the same operations on the same
// segments) wherever it is within reach, and beyond reach the grid must
// say so (a magnitude above reach), for bins smaller and larger than the
// reach.
#include <cellfront/front/front.h>
#include <cellfront/front/segment_grid.h>

#include <cmath>
#include <iostream>
#include <random>
#include <string>
#include <vector>

#include "tests.h"

using namespace dealii;
using namespace cellfront;

int
main()
{
  std::vector<Point<2>> x;
  const unsigned int    n = 400;
  for (unsigned int k = 0; k < n; ++k)
    {
      const double phi = 2. * M_PI * k / n;
      const double r
        = 1. + 0.15 * std::sin(5. * phi) + 0.05 * std::cos(7. * phi);
      x.emplace_back(0.3 + r * std::cos(phi), -0.2 + r * std::sin(phi));
    }
  const front::Front<2> f(x);

  std::mt19937                           random(7);
  std::uniform_real_distribution<double> u(-2., 2.);
  bool                                   ok = true;
  for (const double bin : {0.02, 0.1, 0.5})
    for (const double reach : {0., 0.05, 0.3})
      {
        const front::SegmentGrid grid(x, bin);
        unsigned int sign_errors = 0, distance_errors = 0, reach_errors = 0,
                     near = 0;
        for (unsigned int i = 0; i < 20000; ++i)
          {
            const Point<2> p(0.3 + u(random), -0.2 + u(random));
            const double   exact = f.signed_distance(p);
            const double   d     = grid.signed_distance(p, reach);
            sign_errors += (exact < 0) != (d < 0);
            if (std::abs(exact) <= reach)
              {
                ++near;
                distance_errors += std::abs(d - exact) > 1e-14;
              }
            else
              reach_errors += !(std::abs(d) > reach);
          }
        const std::string what = "bins " + cellfront_tests::sci(bin, 1)
                                 + ", reach " + cellfront_tests::sci(reach, 1);
        std::cout << what << ": " << near << " points within reach"
                  << std::endl;
        ok &= cellfront_tests::check(what + ": signs agree", sign_errors == 0);
        ok &= cellfront_tests::check(what + ": distances within reach agree",
                                     distance_errors == 0);
        ok &= cellfront_tests::check(what + ": beyond reach is beyond reach",
                                     reach_errors == 0);
      }
  return ok ? 0 : 1;
}
