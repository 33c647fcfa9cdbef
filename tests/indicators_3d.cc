// Indicator functions of a 3D membrane (an icosphere of radius R = 1 and
// 2562 vertices) on a distributed mesh, for the distance indicators of the
// factory, with the smoothing width eps = h as in a scene (Q2, kernel width
// factor 1: h_e = h / 2, support 2 h_e):
// - smoothed distance: int I dV exceeds the enclosed volume V by exactly
//   int g(s) s ds * int 2H dA, g(s) = H_eps(-s) - [s < 0] being odd (the
//   constant and s^2 terms of the parallel surfaces' area vanish), i.e. by
//   8 pi R (1/6 - 1/pi^2) eps^2 for a sphere, a relative excess of
//   6 (1/6 - 1/pi^2) (eps / R)^2 = 0.392 (eps / R)^2. The measured excess
//   must be that to 1% (quadrature, and the polyhedron for the sphere;
//   measured 0.02-0.2%) on the two finer meshes, so it converges as h^2
//   with the right constant;
// - sharp distance: int I dV within 0.1% of V on every mesh. This is the
//   quadrature error of a jump over the cut cells, of either sign (3e-4,
//   1e-4, 5e-4 at h = R/2, R/4, R/8), which does not converge
//   monotonically; the point-by-point check below is what tests the sign;
// - the per-cell cache and the shortcut for cells far from the membrane
//   must reproduce H(-d) evaluated point by point (with a grid of its own);
// - with a concentric nucleus holding 44% of the volume (as cells/nucleus
//   makes it), I_nucleus has the same excess over the nucleus's volume with
//   its own radius (to 1%, h = R/4 and R/8; measured 0.0-0.1%), and
//   I_cytoplasm stays the membrane's;
// - poisson (lap I = div G): int I dV converges to the volumes of membrane
//   and nucleus at a mean rate of at least 1, and beyond two kernel
//   supports I is the sharp H(-d) to 1.5e-2 (below, where the Poisson
//   indicator is checked).
#include <cellfront/coupling/indicator.h>
#include <cellfront/front/surface_cell.h>
#include <cellfront/front/triangle_grid.h>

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


  std::vector<front::SurfaceCell> cells;
  cells.push_back(front::make_surface_cell(
    front::icosphere(Point<3>(2.03, 1.96, 2.01), 1., 4),
    nullptr));
  const double volume = cells[0].membrane.volume();
  const double radius = std::cbrt(3. * volume / (4. * M_PI));
  if (root)
    std::cout << "membrane: " << cells[0].membrane.n_vertices()
              << " vertices, volume " << sci(volume, 4)
              << ", equivalent radius " << sci(radius, 4) << std::endl;
  const double excess_constant = 6. * (1. / 6. - 1. / (M_PI * M_PI));

  for (const std::string name : {"smoothed distance", "sharp distance"})
    {
      double largest_mismatch = 0, largest_error = 0;
      for (unsigned int level = 3; level <= 5; ++level)
        {
          parallel::distributed::Triangulation<3> tria(comm);
          const double                            h = 4. / std::pow(2., level);
          const auto                              indicator
            = cellfront_tests::cube_indicator(tria, level, name);
          indicator->update(cells);
          const double              eps = name == "smoothed distance" ? h : 0.;
          const front::TriangleGrid grid(cells[0].membrane, 0.1);

          // Independently: H(-d) point by point.
          const auto expected = [&](const Point<3> &x) {
            const double d = grid.signed_distance(x, eps);
            if (eps > 0 && std::abs(d) < eps)
              return 0.5 * (1. - d / eps - std::sin(M_PI * d / eps) / M_PI);
            return d < 0 ? 1. : 0.;
          };
          auto [integral, mismatch]
            = cellfront_tests::integrate_indicator(tria,
                                                   *indicator,
                                                   3,
                                                   expected,
                                                   /*no_nucleus=*/true);
          largest_mismatch   = std::max(largest_mismatch, mismatch);
          integral           = Utilities::MPI::sum(integral, comm);
          largest_mismatch   = Utilities::MPI::max(largest_mismatch, comm);
          const double error = std::abs(integral - volume) / volume;
          if (name == "smoothed distance")
            {
              const double expected
                = excess_constant * (eps / radius) * (eps / radius);
              const double ratio = (integral - volume) / volume / expected;
              if (root)
                std::cout << name << " h = " << h << ": (int I - V) / V = "
                          << sci((integral - volume) / volume, 3)
                          << ", over 0.392 (eps / R)^2: " << sci(ratio, 3)
                          << std::endl;
              if (level >= 4)
                check(name + " h = " + sci(h, 2)
                        + ": excess = 0.392 (eps / R)^2 to 1%",
                      std::abs(ratio - 1.) < 0.01);
            }
          else
            {
              if (root)
                std::cout << name << " h = " << h
                          << ": |int I - V| / V = " << sci(error, 2)
                          << std::endl;
              largest_error = std::max(largest_error, error);
            }
        }
      if (name == "sharp distance")
        check(name + ": |int I - V| / V < 1e-3 on every mesh",
              largest_error < 1e-3);
      check(name
              + ": cached values equal the first evaluation and H(-d) "
                "point by point (1e-14), no nucleus",
            largest_mismatch < 1e-14);
    }

  // A nucleus: a concentric icosphere holding 44% of the volume (as
  // cells/nucleus makes it), of radius r_n = 0.76 R. Its indicator is the
  // smoothed one of its own surface, with the same excess 0.392 (eps /
  // r_n)^2 of its volume (the identity above holds for any sphere with eps
  // < r_n), and the cytoplasm's indicator stays that of the membrane.
  {
    auto        &cell     = cells[0];
    const double fraction = 0.44;
    cell.nucleus          = front::make_elastic_surface(
      front::icosphere(cell.membrane.centroid(),
                       std::cbrt(3. * fraction * volume / (4. * M_PI)),
                       4),
      nullptr);
    const double nucleus_volume = cell.nucleus->membrane.volume();
    const double r_n            = std::cbrt(3. * nucleus_volume / (4. * M_PI));
    const front::TriangleGrid nucleus_grid(cell.nucleus->membrane, 0.1);
    const front::TriangleGrid membrane_grid(cell.membrane, 0.1);
    double                    largest_mismatch = 0;
    for (unsigned int level = 4; level <= 5; ++level)
      {
        parallel::distributed::Triangulation<3> tria(comm);
        const double                            h = 4. / std::pow(2., level);
        const auto                              indicator
          = cellfront_tests::cube_indicator(tria, level, "smoothed distance");
        indicator->update(cells);
        const double eps      = h;
        const auto   expected = [eps](const front::TriangleGrid &grid) {
          return [&grid, eps](const Point<3> &x) {
            const double d = grid.signed_distance(x, eps);
            if (std::abs(d) < eps)
              return 0.5 * (1. - d / eps - std::sin(M_PI * d / eps) / M_PI);
            return d < 0 ? 1. : 0.;
          };
        };
        auto [nucleus_integral, nucleus_mismatch]
          = cellfront_tests::integrate_indicator(tria,
                                                 *indicator,
                                                 3,
                                                 expected(nucleus_grid),
                                                 false,
                                                 /*of_nucleus=*/true);
        auto [integral, mismatch]
          = cellfront_tests::integrate_indicator(tria,
                                                 *indicator,
                                                 3,
                                                 expected(membrane_grid));
        largest_mismatch
          = std::max({largest_mismatch,
                      Utilities::MPI::max(nucleus_mismatch, comm),
                      Utilities::MPI::max(mismatch, comm)});
        nucleus_integral   = Utilities::MPI::sum(nucleus_integral, comm);
        integral           = Utilities::MPI::sum(integral, comm);
        const double ratio = (nucleus_integral - nucleus_volume)
                             / nucleus_volume
                             / (excess_constant * (eps / r_n) * (eps / r_n));
        const double membrane_ratio
          = (integral - volume) / volume
            / (excess_constant * (eps / radius) * (eps / radius));
        if (root)
          std::cout << "nucleus (r_n = " << sci(r_n, 4) << ") h = " << h
                    << ": (int I_n - V_n) / V_n over 0.392 (eps / r_n)^2: "
                    << sci(ratio, 3) << "; the membrane's over 0.392 (eps / "
                    << "R)^2: " << sci(membrane_ratio, 3) << std::endl;
        check("nucleus h = " + sci(h, 2)
                + ": excess = 0.392 (eps / r_n)^2 to 1%, the membrane's "
                  "0.392 (eps / R)^2 to 1%",
              std::abs(ratio - 1.) < 0.01
                && std::abs(membrane_ratio - 1.) < 0.01);
      }
    check("nucleus: I_n and I_c equal H(-d) of their own surfaces point by "
          "point (1e-14)",
          largest_mismatch < 1e-14);
  }
  // The Poisson indicator (lap I = div G, G the spread -n dA of the
  // triangles, clipped to [0, 1]), membrane and nucleus: int I dV converges
  // to the enclosed volumes at least at first order (the clipping costs
  // conservation at O(h), as in 2D: tests/indicators; measured rates 1.8
  // and 1.7), and two kernel supports (2 h) away from each surface I is the
  // sharp H(-d): there I is the double-layer potential of the triangles
  // with their centroids as one-point rule, whose error is set by the
  // edges, not by h (measured 0.51-0.71% at h = R/2 to R/8; the tolerance
  // is twice that).
  {
    const auto               &cell           = cells[0];
    const double              nucleus_volume = cell.nucleus->membrane.volume();
    const front::TriangleGrid nucleus_grid(cell.nucleus->membrane, 0.1);
    const front::TriangleGrid membrane_grid(cell.membrane, 0.1);
    std::vector<double>       errors, nucleus_errors;
    double                    largest_far = 0;
    for (unsigned int level = 3; level <= 5; ++level)
      {
        parallel::distributed::Triangulation<3> tria(comm);
        const double                            h = 4. / std::pow(2., level);
        const auto                              indicator
          = cellfront_tests::cube_indicator(tria, level, "poisson");
        indicator->update(cells);
        // H(-d) beyond the support, NaN (not compared) within it.
        const double width     = 2. * h;
        const auto   sharp_far = [width](const front::TriangleGrid &grid) {
          return [&grid, width](const Point<3> &x) {
            const double d = grid.signed_distance(x, width);
            if (std::abs(d) < width)
              return std::numeric_limits<double>::quiet_NaN();
            return d < 0 ? 1. : 0.;
          };
        };
        auto [nucleus_integral, nucleus_far]
          = cellfront_tests::integrate_indicator(tria,
                                                 *indicator,
                                                 3,
                                                 sharp_far(nucleus_grid),
                                                 false,
                                                 /*of_nucleus=*/true);
        auto [integral, far]
          = cellfront_tests::integrate_indicator(tria,
                                                 *indicator,
                                                 3,
                                                 sharp_far(membrane_grid));
        integral         = Utilities::MPI::sum(integral, comm);
        nucleus_integral = Utilities::MPI::sum(nucleus_integral, comm);
        far = Utilities::MPI::max(std::max(far, nucleus_far), comm);
        errors.push_back(std::abs(integral - volume) / volume);
        nucleus_errors.push_back(std::abs(nucleus_integral - nucleus_volume)
                                 / nucleus_volume);
        if (level >= 4)
          largest_far = std::max(largest_far, far);
        if (root)
          std::cout << "poisson h = " << h
                    << ": |int I - V| / V = " << sci(errors.back(), 2)
                    << ", nucleus " << sci(nucleus_errors.back(), 2)
                    << "; largest |I - H(-d)| beyond two supports "
                    << sci(far, 2) << std::endl;
      }
    const double rate = 0.5 * std::log2(errors[0] / errors[2]);
    const double nucleus_rate
      = 0.5 * std::log2(nucleus_errors[0] / nucleus_errors[2]);
    if (root)
      std::cout << "poisson: mean rates " << sci(rate, 1) << ", nucleus "
                << sci(nucleus_rate, 1) << std::endl;
    check("poisson: int I dV -> V at mean rate >= 1, membrane and nucleus",
          rate >= 1. && nucleus_rate >= 1.);
    check("poisson: I = H(-d) beyond two supports to 1.5e-2 (h = R/4, R/8)",
          largest_far < 1.5e-2);
  }
  return check.ok ? 0 : 1;
}
