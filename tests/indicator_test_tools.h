// Shared helper of the indicator tests (indicators, indicators_3d).
#pragma once

#include <cellfront/coupling/indicator.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/grid/grid_generator.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_values.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "tests.h"

namespace cellfront_tests
{
  /// Checks of a parallel test: rank 0 prints them, every rank remembers
  /// whether all passed (the values checked are the same on every rank).
  class ParallelChecks
  {
  public:
    explicit ParallelChecks(const MPI_Comm comm)
      : root(dealii::Utilities::MPI::this_mpi_process(comm) == 0)
    {}

    void
    operator()(const std::string &what, const bool passed)
    {
      if (root)
        check(what, passed);
      ok = ok && passed;
    }

    const bool root;
    bool       ok = true;
  };

  /// The indicator `name` on the cube [0, 4]^dim refined `level` times, set
  /// up as a scene would (Q2, kernel width factor 1: kernel width h / 2,
  /// support h).
  template <int dim>
  std::unique_ptr<cellfront::coupling::Indicator<dim>>
  cube_indicator(dealii::Triangulation<dim> &tria,
                 const unsigned int          level,
                 const std::string          &name)
  {
    dealii::GridGenerator::hyper_cube(tria, 0, 4, /*colorize=*/true);
    tria.refine_global(level);
    const double                             h = 4. / std::pow(2., level);
    cellfront::coupling::IndicatorSetup<dim> setup;
    setup.triangulation   = &tria;
    setup.kernel_width    = h / 2;
    setup.support_radius  = h;
    setup.smoothing_width = h;
    return cellfront::coupling::create_indicator<dim>(name, setup);
  }

  /**
   * Over the locally owned cells, with `n_points` Gauss points per
   * direction: int I_cytoplasm dx, and the largest difference between a
   * second call of values() (served from the cache) and the first, between
   * I_cytoplasm and expected(x) where that is a number (not NaN), and of
   * I_nucleus from 0 when `no_nucleus`. With `of_nucleus`, the same of
   * I_nucleus instead of I_cytoplasm. Local to this rank: sum and max over
   * the ranks.
   */
  template <int dim, typename Expected>
  std::pair<double, double>
  integrate_indicator(const dealii::Triangulation<dim>          &tria,
                      const cellfront::coupling::Indicator<dim> &indicator,
                      const unsigned int                         n_points,
                      const Expected                             expected,
                      const bool no_nucleus = false,
                      const bool of_nucleus = false)
  {
    const dealii::QGauss<dim> quadrature(n_points);
    const dealii::FE_Q<dim>   fe(1);
    dealii::FEValues<dim>     fe_values(fe,
                                    quadrature,
                                    dealii::update_quadrature_points
                                      | dealii::update_JxW_values);
    std::vector<double>       I, In, again, again_n;
    std::pair<double, double> result{0., 0.};
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          fe_values.reinit(cell);
          const auto &x = fe_values.get_quadrature_points();
          indicator.values(cell, x, I, In);
          indicator.values(cell, x, again, again_n);
          if (of_nucleus)
            {
              std::swap(I, In);
              std::swap(again, again_n);
            }
          for (unsigned int q = 0; q < quadrature.size(); ++q)
            {
              result.first += I[q] * fe_values.JxW(q);
              double mismatch = std::abs(again[q] - I[q]);
              if (no_nucleus)
                mismatch = std::max(mismatch, std::abs(In[q]));
              const double H = expected(x[q]);
              if (!std::isnan(H))
                mismatch = std::max(mismatch, std::abs(H - I[q]));
              result.second = std::max(result.second, mismatch);
            }
        }
    return result;
  }
} // namespace cellfront_tests
