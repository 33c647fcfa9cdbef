// Front-fluid transfer on a distributed Q2 mesh with hanging nodes, for both
// coupling methods (the regularized delta with each kernel): spreading
// conserves the total force, interpolation of a linear velocity field and its
// gradient is exact, and spreading is the adjoint of interpolation (same
// weights). (The indicator functions are tested in indicators.cc.)
#include <cellfront/coupling/delta_coupling.h>
#include <cellfront/front/initial_shapes.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_generator.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>

#include <deal.II/numerics/vector_tools.h>

#include "tests.h"

using namespace dealii;
using namespace cellfront;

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

  // The regularized delta with its default (cosine) kernel and with the other
  // kernels by name, and the point evaluation.
  using Method   = coupling::DeltaCoupling<2>::Method;
  const double h = 4. / 16.; // finest cells
  for (const std::string name : {"regularized delta",
                                 "regularized delta, peskin 4-point",
                                 "regularized delta, roma 3-point",
                                 "point evaluation"})
    {
      const Method                 method = name == "point evaluation" ?
                                              Method::point_evaluation :
                                              Method::regularized_delta;
      const std::string::size_type comma  = name.find(", ");
      const auto                   transfer_pointer
        = comma == std::string::npos ?
            std::make_unique<coupling::DeltaCoupling<2>>(dofs,
                                                         method,
                                                         h / 2,
                                                         4) :
            std::make_unique<coupling::DeltaCoupling<2>>(
              dofs,
              method,
              h / 2,
              4,
              coupling::create_delta_kernel(name.substr(comma + 2)));
      coupling::DeltaCoupling<2> &transfer = *transfer_pointer;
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

  return ok ? 0 : 1;
}
