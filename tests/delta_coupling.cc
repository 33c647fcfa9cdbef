// Front-fluid transfer on a distributed Q2 mesh with hanging nodes, for both
// coupling methods: spreading conserves the total force, interpolation of a
// linear velocity field is exact, and spreading is the adjoint of
// interpolation (same weights). Then the indicator function of a front
// integrates to the front's area with an error falling as h^2.
#include <cellfront/coupling/delta_coupling.h>
#include <cellfront/coupling/immersed_cells.h>
#include <cellfront/front/initial_shapes.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/grid/grid_generator.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>
#include <deal.II/fe/fe_values.h>

#include <deal.II/numerics/vector_tools.h>

#include "tests.h"

using namespace dealii;
using namespace cellfront;

using cellfront_tests::sci;

class LinearVelocity : public Function<2>
{
public:
  LinearVelocity()
    : Function<2>(2)
  {}
  double
  value(const Point<2> &p, const unsigned int c) const override
  {
    return c == 0 ? 1 + 2 * p[0] - p[1] : 3 - p[0] + 0.5 * p[1];
  }
};

bool root_rank = true;

bool
check(const std::string &what, const bool ok)
{
  if (root_rank)
    cellfront_tests::check(what, ok);
  return ok;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  const bool root = Utilities::MPI::this_mpi_process(comm) == 0;
  root_rank       = root;
  bool ok         = true;

  parallel::distributed::Triangulation<2> tria(comm);
  GridGenerator::hyper_cube(tria, 0, 4);
  tria.refine_global(3);
  // Refine the left half once more: the front crosses hanging nodes.
  for (const auto &cell : tria.active_cell_iterators())
    if (cell->is_locally_owned() && cell->center()[0] < 2.)
      cell->set_refine_flag();
  tria.execute_coarsening_and_refinement();

  const FESystem<2> fe(FE_Q<2>(2), 2);
  DoFHandler<2>     dofs(tria);
  dofs.distribute_dofs(fe);
  IndexSet relevant;
  DoFTools::extract_locally_relevant_dofs(dofs, relevant);
  AffineConstraints<double> constraints(relevant);
  DoFTools::make_hanging_node_constraints(dofs, constraints);
  constraints.close();

  using VectorType = TrilinosWrappers::MPI::Vector;
  VectorType u_owned(dofs.locally_owned_dofs(), comm);
  VectorTools::interpolate(dofs, LinearVelocity(), u_owned);
  constraints.distribute(u_owned);
  VectorType u(dofs.locally_owned_dofs(), relevant, comm);
  u = u_owned;

  const auto markers = front::circle(Point<2>(2.03, 1.96), 0.7, 50);
  std::vector<Tensor<1, 2>> F(markers.size());
  Tensor<1, 2>              total_force;
  for (unsigned int m = 0; m < markers.size(); ++m)
    {
      F[m] = Tensor<1, 2>({std::sin(1. + m), std::cos(2. * m)});
      total_force += F[m];
    }

  const double h = 4. / 16.; // finest cells
  for (const auto method :
       {coupling::DeltaCoupling<2>::Method::regularized_delta,
        coupling::DeltaCoupling<2>::Method::point_evaluation})
    {
      const std::string name
        = method == coupling::DeltaCoupling<2>::Method::regularized_delta ?
            "regularized delta" :
            "point evaluation";
      coupling::DeltaCoupling<2> transfer(dofs, method, h / 2, 4);
      transfer.reinit(markers);

      std::vector<Tensor<1, 2>> U;
      transfer.interpolate(u, U);
      double max_error = 0;
      for (unsigned int m = 0; m < markers.size(); ++m)
        for (unsigned int c = 0; c < 2; ++c)
          max_error
            = std::max(max_error,
                       std::abs(U[m][c]
                                - LinearVelocity().value(markers[m], c)));
      ok &= check(name + ": linear velocity interpolated exactly (1e-12)",
                  max_error < 1e-12);

      // Its gradient, [[2, -1], [-1, 0.5]], too (the same weights applied
      // to grad u_h; the fluid stress profiles use it).
      std::vector<Tensor<2, 2>> G;
      transfer.interpolate_gradient(u, G);
      const Tensor<2, 2> exact({{2., -1.}, {-1., 0.5}});
      double             max_gradient_error = 0;
      for (const auto &g : G)
        max_gradient_error = std::max(max_gradient_error, (g - exact).norm());
      ok &= check(name + ": its gradient interpolated exactly (1e-10)",
                  max_gradient_error < 1e-10);

      VectorType rhs(dofs.locally_owned_dofs(), comm);
      transfer.spread(F, constraints, rhs);
      rhs.compress(VectorOperation::add);
      // Sum of the right-hand side per component: the force on the fluid.
      const std::vector<IndexSet> components
        = DoFTools::locally_owned_dofs_per_component(dofs);
      Tensor<1, 2> spread_total;
      for (unsigned int c = 0; c < 2; ++c)
        {
          double s = 0;
          for (const auto i : components[c])
            s += rhs(i);
          spread_total[c] = Utilities::MPI::sum(s, comm);
        }
      ok &= check(name + ": total force conserved (1e-12)",
                  (spread_total - total_force).norm() < 1e-12);

      double work_markers = 0;
      for (unsigned int m = 0; m < markers.size(); ++m)
        work_markers += F[m] * U[m];
      const double work_fluid = rhs * u_owned;
      ok &= check(name + ": sum F.U(X) = u . rhs (adjoint, 1e-11)",
                  std::abs(work_markers - work_fluid) < 1e-11);
    }

  // Indicators: int I dx against the polygon's own area, h = 1/2 .. 1/16 on
  // a uniform mesh (kernel half-width h_e = h/2, smoothing over 2 h_e), for
  // the smoothed distance and the paper's Poisson construction.
  for (const std::string method : {"smoothed distance", "poisson"})
    {
      std::vector<front::Cell<2>> cells;
      const auto circle = front::circle(Point<2>(2.03, 1.96), 0.7, 400);
      cells.push_back(
        front::Cell<2>{front::Front<2>(circle), std::nullopt, {}, {}});
      const double                 area = cells[0].membrane.area();
      coupling::CouplingParameters parameters;
      parameters.indicator = method;
      double previous = 0, first = 0;
      for (unsigned int level = 3; level <= 6; ++level)
        {
          parallel::distributed::Triangulation<2> uniform(comm);
          GridGenerator::hyper_cube(uniform, 0, 4, /*colorize=*/true);
          uniform.refine_global(level);
          DoFHandler<2> d(uniform);
          d.distribute_dofs(fe);
          coupling::ImmersedCells<2> immersed(cells, parameters);
          const double               hc = 4. / std::pow(2., level);
          immersed.attach(d, 2, hc, false);
          immersed.update_indicators();
          const QGauss<2>     quadrature(4);
          FEValues<2>         fe_values(fe,
                                quadrature,
                                update_quadrature_points | update_JxW_values);
          std::vector<double> I, In;
          double              integral = 0;
          for (const auto &cell : d.active_cell_iterators())
            if (cell->is_locally_owned())
              {
                fe_values.reinit(cell);
                immersed.indicators(cell,
                                    fe_values.get_quadrature_points(),
                                    I,
                                    In);
                for (unsigned int q = 0; q < quadrature.size(); ++q)
                  integral += I[q] * fe_values.JxW(q);
              }
          integral           = Utilities::MPI::sum(integral, comm);
          const double error = std::abs(integral - area);
          if (root)
            std::cout << method << " indicator h = " << hc
                      << ": |int I - area| = " << sci(error, 1)
                      << (previous > 0 ?
                            ", rate " + sci(std::log2(previous / error), 1) :
                            std::string())
                      << std::endl;
          // The smoothed distance converges as h^2 (the smoothed Heaviside is
          // symmetric: the error is the curvature term). The Poisson field
          // is clipped to [0, 1], which costs conservation at O(h): assert
          // first order over the three refinements.
          if (level == 6)
            {
              if (method == "smoothed distance")
                ok &= check(method
                              + " indicator: area error rate >= 1.8 "
                                "(theory 2)",
                            std::log2(previous / error) >= 1.8);
              else
                ok &= check(method
                              + " indicator: mean area error rate >= 1 "
                                "over three refinements",
                            std::log2(first / error) / 3 >= 1.);
            }
          if (level == 3)
            first = error;
          previous = error;
        }
    }
  return ok ? 0 : 1;
}
