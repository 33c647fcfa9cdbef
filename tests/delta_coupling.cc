// Front-fluid transfer on a distributed Q2 mesh with hanging nodes, for both
// coupling methods (the regularized delta with each kernel), in 2D (markers
// on a circle) and 3D (on a sphere; the tensor-product kernels): spreading
// conserves the total force, interpolation of a linear velocity field and its
// gradient is exact, and spreading is the adjoint of interpolation (same
// weights). Once on axis-parallel boxes (the kernel's separable path) and
// once on bent cells (the general one), and with 2 Gauss points instead of
// 4 in the refined cells. (The indicator functions are tested
// in indicators.cc.)
#include <cellfront/coupling/delta_coupling.h>
#include <cellfront/front/initial_shapes.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>

#include <deal.II/grid/grid_generator.h>
#include <deal.II/grid/grid_tools.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>

#include <deal.II/numerics/vector_tools.h>

#include "tests.h"

using namespace dealii;
using namespace cellfront;

// u = b + A x with A = [[2, -1, 0.5], [-1, 0.5, 1], [0.25, -0.5, -1]] (its
// leading dim x dim block) and b = (1, 3, -2).
template <int dim>
Tensor<2, dim>
velocity_gradient()
{
  const double   a[3][3] = {{2., -1., 0.5}, {-1., 0.5, 1.}, {0.25, -0.5, -1.}};
  Tensor<2, dim> A;
  for (unsigned int i = 0; i < dim; ++i)
    for (unsigned int j = 0; j < dim; ++j)
      A[i][j] = a[i][j];
  return A;
}

template <int dim>
class LinearVelocity : public Function<dim>
{
public:
  LinearVelocity()
    : Function<dim>(dim)
  {}
  double
  value(const Point<dim> &p, const unsigned int c) const override
  {
    const double b[3] = {1., 3., -2.};
    return b[c] + velocity_gradient<dim>()[c] * p;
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

// Markers on a circle (2D) or, by the golden-angle spiral, a sphere (3D).
template <int dim>
std::vector<Point<dim>>
front_markers(const Point<dim> &centre, const double radius)
{
  if constexpr (dim == 2)
    return front::circle(centre, radius, 50);
  else
    {
      const unsigned int      n = 200;
      std::vector<Point<dim>> x;
      for (unsigned int k = 0; k < n; ++k)
        {
          const double z   = 1. - (2. * k + 1.) / n;
          const double r   = std::sqrt(1. - z * z);
          const double phi = k * M_PI * (3. - std::sqrt(5.));
          x.push_back(
            centre
            + radius * Point<dim>(r * std::cos(phi), r * std::sin(phi), z));
        }
      return x;
    }
}

template <int dim>
bool
run(const MPI_Comm comm, const bool bent)
{
  bool ok = true;
  // 2D: 16 x 16 cells, 3D: 8^3, the left half refined once more.
  parallel::distributed::Triangulation<dim> tria(comm);
  GridGenerator::hyper_cube(tria, 0, 4);
  tria.refine_global(dim == 2 ? 3 : 2);
  // Refine the left half once more: the front crosses hanging nodes.
  for (const auto &cell : tria.active_cell_iterators())
    if (cell->is_locally_owned() && cell->center()[0] < 2.)
      cell->set_refine_flag();
  tria.execute_coarsening_and_refinement();
  // Bent cells: x moves by a sine in x and y that keeps the cube's faces,
  // so that no cell is a box and its Gauss points form no grid. MappingQ1
  // keeps linear fields in the Q2 space, and the checks stay exact.
  if (bent)
    GridTools::transform(
      [](Point<dim> p) {
        p[0] += 0.15 * std::sin(M_PI * p[0] / 4.) * std::sin(M_PI * p[1] / 2.);
        return p;
      },
      tria);

  const FESystem<dim> fe(FE_Q<dim>(2), dim);
  DoFHandler<dim>     dofs(tria);
  dofs.distribute_dofs(fe);
  IndexSet relevant;
  DoFTools::extract_locally_relevant_dofs(dofs, relevant);
  AffineConstraints<double> constraints(relevant);
  DoFTools::make_hanging_node_constraints(dofs, constraints);
  constraints.close();

  using VectorType = TrilinosWrappers::MPI::Vector;
  VectorType u_owned(dofs.locally_owned_dofs(), comm);
  VectorTools::interpolate(dofs, LinearVelocity<dim>(), u_owned);
  constraints.distribute(u_owned);
  VectorType u(dofs.locally_owned_dofs(), relevant, comm);
  u = u_owned;

  Point<dim> centre;
  for (unsigned int d = 0; d < dim; ++d)
    centre[d] = 2.03 - 0.07 * d;
  const auto markers = front_markers(centre, dim == 2 ? 0.7 : 1.1);
  std::vector<Tensor<1, dim>> F(markers.size());
  Tensor<1, dim>              total_force;
  for (unsigned int m = 0; m < markers.size(); ++m)
    {
      for (unsigned int d = 0; d < dim; ++d)
        F[m][d] = std::sin(1. + m + 2. * d) + 0.3 * std::cos(2. * m * (d + 1));
      total_force += F[m];
    }
  const std::string where
    = std::string(dim == 2 ? "2D, " : "3D, ") + (bent ? "bent cells, " : "");

  // The regularized delta with its default (cosine) kernel and with the other
  // kernels by name, and the point evaluation.
  using Method   = typename coupling::DeltaCoupling<dim>::Method;
  const double h = dim == 2 ? 4. / 16. : 4. / 8.; // finest cells
  // "2 points in finer cells": the cells of the refined half (h, half of
  // 2 h) take 2 Gauss points per direction, the others 4; the front
  // crosses from one to the other.
  for (const std::string name : {"regularized delta",
                                 "regularized delta, peskin 4-point",
                                 "regularized delta, roma 3-point",
                                 "regularized delta, 2 points in finer cells",
                                 "point evaluation"})
    {
      const Method method = name == "point evaluation" ?
                              Method::point_evaluation :
                              Method::regularized_delta;
      const bool   finer  = name.find("finer cells") != std::string::npos;
      const std::string::size_type comma
        = finer ? std::string::npos : name.find(", ");
      const auto transfer_pointer
        = comma == std::string::npos ?
            std::make_unique<coupling::DeltaCoupling<dim>>(dofs,
                                                           method,
                                                           h / 2,
                                                           4) :
            std::make_unique<coupling::DeltaCoupling<dim>>(
              dofs,
              method,
              h / 2,
              4,
              coupling::create_delta_kernel(name.substr(comma + 2)));
      coupling::DeltaCoupling<dim> &transfer = *transfer_pointer;
      if (finer)
        transfer.set_finer_cell_quadrature(2 * h, 2);
      transfer.reinit(markers);

      std::vector<Tensor<1, dim>> U;
      transfer.interpolate(u, U);
      double max_error = 0;
      for (unsigned int m = 0; m < markers.size(); ++m)
        for (unsigned int c = 0; c < dim; ++c)
          max_error
            = std::max(max_error,
                       std::abs(U[m][c]
                                - LinearVelocity<dim>().value(markers[m], c)));
      ok &= check(where + name
                    + ": linear velocity interpolated exactly (1e-12)",
                  max_error < 1e-12);

      // Its gradient A too (the same weights applied to grad u_h; the
      // fluid stress profiles use it).
      std::vector<Tensor<2, dim>> G;
      transfer.interpolate_gradient(u, G);
      const Tensor<2, dim> exact              = velocity_gradient<dim>();
      double               max_gradient_error = 0;
      for (const auto &g : G)
        max_gradient_error = std::max(max_gradient_error, (g - exact).norm());
      ok &= check(where + name + ": its gradient interpolated exactly (1e-10)",
                  max_gradient_error < 1e-10);

      VectorType rhs(dofs.locally_owned_dofs(), comm);
      transfer.spread(F, constraints, rhs);
      rhs.compress(VectorOperation::add);
      // Sum of the right-hand side per component: the force on the fluid.
      const std::vector<IndexSet> components
        = DoFTools::locally_owned_dofs_per_component(dofs);
      Tensor<1, dim> spread_total;
      for (unsigned int c = 0; c < dim; ++c)
        {
          double s = 0;
          for (const auto i : components[c])
            s += rhs(i);
          spread_total[c] = Utilities::MPI::sum(s, comm);
        }
      ok &= check(where + name + ": total force conserved (1e-12)",
                  (spread_total - total_force).norm() < 1e-12);

      double work_markers = 0;
      for (unsigned int m = 0; m < markers.size(); ++m)
        work_markers += F[m] * U[m];
      const double work_fluid = rhs * u_owned;
      ok &= check(where + name + ": sum F.U(X) = u . rhs (adjoint, 1e-11)",
                  std::abs(work_markers - work_fluid) < 1e-11);
    }

  return ok;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  root_rank = Utilities::MPI::this_mpi_process(comm) == 0;
  bool ok   = run<2>(comm, false);
  ok        = run<3>(comm, false) && ok;
  ok        = run<2>(comm, true) && ok;
  ok        = run<3>(comm, true) && ok;
  return ok ? 0 : 1;
}
