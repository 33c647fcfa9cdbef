// Indicator functions of a front on a distributed mesh, for every indicator
// of the factory: int I dx converges to the polygon's own area (smoothed
// distance as h^2: the smoothed Heaviside is symmetric, the error is the
// curvature term; the Poisson field, clipped to [0, 1], at least as h; the
// sharp test as h^1.5 or better on average: its quadrature error). The
// distance indicator's per-cell cache and its shortcut for cells far from the
// front must reproduce the smoothed Heaviside evaluated point by point.
#include <cellfront/coupling/indicator.h>
#include <cellfront/front/initial_shapes.h>

#include <deal.II/grid/grid_generator.h>

#include <deal.II/distributed/tria.h>

#include <limits>

#include "indicator_test_tools.h"
#include "tests.h"

using namespace dealii;
using namespace cellfront;

using cellfront_tests::sci;

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  cellfront_tests::ParallelChecks  check(comm);
  const bool                       root = check.root;


  std::vector<front::Cell<2>> cells;
  cells.push_back(front::Cell<2>{
    front::Front<2>(front::circle(Point<2>(2.03, 1.96), 0.7, 400)),
    std::nullopt,
    {},
    {}});
  const double area = cells[0].membrane.area();

  for (const std::string name :
       {"smoothed distance", "sharp distance", "poisson"})
    {
      double previous = 0, first = 0, largest_mismatch = 0;
      for (unsigned int level = 3; level <= 6; ++level)
        {
          parallel::distributed::Triangulation<2> tria(comm);
          const double                            hc = 4. / std::pow(2., level);
          // Q2 velocity with kernel width factor 1: h_e = h / 2, support 2 h_e.
          const auto indicator
            = cellfront_tests::cube_indicator(tria, level, name);
          indicator->update(cells);

          // Independently: H(-d) point by point (not for poisson).
          const auto expected = [&](const Point<2> &x) {
            if (name == "poisson")
              return std::numeric_limits<double>::quiet_NaN();
            const double d = cells[0].membrane.signed_distance(x);
            const double e = hc;
            if (name == "sharp distance")
              return d < 0 ? 1. : 0.;
            return -d <= -e ?
                     0. :
                   -d >= e ?
                     1. :
                     0.5 * (1. - d / e + std::sin(-M_PI * d / e) / M_PI);
          };
          auto [integral, mismatch]
            = cellfront_tests::integrate_indicator(tria,
                                                   *indicator,
                                                   4,
                                                   expected);
          largest_mismatch   = std::max(largest_mismatch, mismatch);
          integral           = Utilities::MPI::sum(integral, comm);
          largest_mismatch   = Utilities::MPI::max(largest_mismatch, comm);
          const double error = std::abs(integral - area);
          if (root)
            std::cout << name << " indicator h = " << hc
                      << ": |int I - area| / area = " << sci(error / area, 2)
                      << (previous > 0 ?
                            ", rate " + sci(std::log2(previous / error), 1) :
                            std::string())
                      << std::endl;
          if (level == 3)
            first = error;
          if (level == 6)
            {
              const double last_rate = std::log2(previous / error);
              const double mean_rate = std::log2(first / error) / 3;
              if (name == "smoothed distance")
                check(name + ": last rate >= 1.8 (theory 2)", last_rate >= 1.8);
              else if (name == "sharp distance")
                check(name + ": mean rate >= 1.5 over three refinements",
                      mean_rate >= 1.5);
              else
                check(name
                        + ": mean rate >= 1 over three refinements (the "
                          "clipping costs conservation at O(h))",
                      mean_rate >= 1.);
            }
          previous = error;
        }
      check(name + ": cached values equal the first evaluation"
              + (name == "poisson" ? std::string() :
                                     " and H(-d) point by point")
              + " (1e-14)",
            largest_mismatch < 1e-14);
    }
  return check.ok ? 0 : 1;
}
