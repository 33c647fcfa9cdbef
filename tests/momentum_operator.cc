// The matrix-free momentum operator (flow/momentum_operator.h) against the
// momentum matrix the solver assembles (MomentumAssembler into a
// MomentumMatrix): on channels refined in their middle half, so that
// hanging nodes run across them, with periodic inlet and outlet and no-slip
// walls, A x of both agree to round-off on the unconstrained rows for a fixed x
// with values at every free dof. Three materials: rho and mu smooth
// functions of x in 2D and 3D (the full assembly), and a disk of other rho
// and mu in a constant plasma in 2D (the plasma's matrix plus corrections).
// The same with a Poiseuille inlet and a do-nothing outlet instead of the
// periodic pair (the face term -(mu (grad u)^T n, v) there), refined also at
// the outlet so that hanging nodes lie on it. The operator's diagonal
// against the matrix's on the free rows, in every case. The channels' cells
// are boxes, on which the operator works at its points in place; in a
// last case the mesh is bent (y moved by a sine that keeps the walls and the
// periodic sides in place), so that the general cells' loop is compared too.

#include <cellfront/flow/flow_dofs.h>
#include <cellfront/flow/momentum_assembler.h>
#include <cellfront/flow/momentum_matrix.h>
#include <cellfront/flow/momentum_operator.h>
#include <cellfront/flow/time_history.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_acceptor.h>
#include <deal.II/base/timer.h>

#include <deal.II/grid/grid_tools.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/mapping_q1.h>

#include <cmath>
#include <iostream>
#include <string>

#include "flow_setup.h"
#include "flow_test_cases.h"
#include "tests.h"

using namespace dealii;
using namespace cellfront;
using namespace cellfront_tests::flow_cases;

namespace
{
  // Across the outlet.
  flow::MaterialModel<2>::CellFluids
  with_disk_at_outlet(flow::MaterialModel<2> &material)
  {
    return add_disk(material, Point<2>(1.9, 0.45));
  }

  template <int dim>
  void
  compare(const std::string &name,
          const std::string &parameters,
          typename flow::MaterialModel<dim>::CellFluids (*add_cells)(
            flow::MaterialModel<dim> &),
          const bool bent = false)
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    // The parameter handler is global: forget the entries (and their
    // actions on the objects) of the case before.
    ParameterAcceptor::prm.clear();
    cellfront_tests::FlowSetupOf<dim>         setup(parameters.c_str());
    parallel::distributed::Triangulation<dim> triangulation(comm);
    make_channel(setup, triangulation, true);
    if (bent)
      {
        const double length = setup.mesh.length(setup.units);
        const double height = setup.mesh.height(setup.units);
        GridTools::transform(
          [&](const Point<dim> &p) {
            Point<dim> q = p;
            q[1] += 0.05 * height * std::sin(numbers::PI * p[0] / length)
                    * std::sin(numbers::PI * p[1] / height);
            return q;
          },
          triangulation);
      }
    // The cells' fluids, for as long as this comparison runs.
    typename flow::MaterialModel<dim>::CellFluids cell_fluids;
    if (add_cells)
      cell_fluids = add_cells(setup.material);

    flow::FlowDoFs<dim> dofs(triangulation,
                             setup.boundary_conditions,
                             setup.flow_parameters.velocity_degree);
    dofs.distribute(0.);
    AffineConstraints<double> hanging(dofs.velocity_relevant);
    DoFTools::make_hanging_node_constraints(dofs.velocity, hanging);
    unsigned int n_hanging = 0;
    for (const auto i : dofs.velocity_owned)
      n_hanging += hanging.is_constrained(i) ? 1 : 0;
    n_hanging = Utilities::MPI::sum(n_hanging, comm);

    // The matrix of a BDF2 step of length dt.
    const double           dt = 0.01;
    flow::StepCoefficients c{1.5, -2., 0.5, 2., -1., 0., 0., false};
    flow::TimeHistory      history;
    history.reinit(dofs.velocity_owned,
                   dofs.velocity_relevant,
                   dofs.pressure_owned,
                   dofs.pressure_relevant,
                   comm);
    TimerOutput               timer(comm,
                      std::cout,
                      TimerOutput::never,
                      TimerOutput::wall_times);
    flow::MomentumMatrix<dim> matrix(dofs);
    matrix.reinit(setup.material.constant_background());
    flow::MomentumAssembler<dim>  assembler(dofs,
                                           setup.flow_parameters,
                                           setup.material,
                                           nullptr,
                                           timer);
    flow::TimeHistory::VectorType rhs(dofs.velocity_owned, comm);
    assembler.assemble(true, c, dt, 0., history, {}, matrix, rhs);

    const std::vector<types::boundary_id> do_nothing_sides
      = setup.boundary_conditions.do_nothing_sides();
    flow::MomentumOperator<dim> op;
    op.reinit(MappingQ1<dim>(),
              dofs.velocity,
              dofs.velocity_constraints,
              do_nothing_sides);
    op.set_coefficients(setup.material, 0., c.alpha0 / dt);

    // x at the free dofs: values of every sign and size, from the index.
    flow::TimeHistory::VectorType x(dofs.velocity_owned, comm),
      ax(dofs.velocity_owned, comm);
    typename flow::MomentumOperator<dim>::VectorType x_free, ax_free;
    op.initialize_dof_vector(x_free);
    op.initialize_dof_vector(ax_free);
    for (const auto i : dofs.velocity_owned)
      {
        const double value = dofs.velocity_constraints.is_constrained(i) ?
                               0. :
                               std::sin(1.3 * i + 0.7);
        x(i)               = value;
        x_free(i)          = value;
      }
    x.compress(VectorOperation::insert);
    matrix.matrix.vmult(ax, x);
    op.vmult(ax_free, x_free);

    typename flow::MomentumOperator<dim>::VectorType diagonal;
    op.compute_diagonal(dofs.velocity_constraints, diagonal);

    // Squared differences and norms of A x and of the diagonal.
    double sums[4] = {0., 0., 0., 0.};
    for (const auto i : dofs.velocity_owned)
      if (!dofs.velocity_constraints.is_constrained(i))
        {
          sums[0] += (ax(i) - ax_free(i)) * (ax(i) - ax_free(i));
          sums[1] += ax(i) * ax(i);
          const double d = matrix.matrix.diag_element(i);
          sums[2] += (d - diagonal(i)) * (d - diagonal(i));
          sums[3] += d * d;
        }
    Utilities::MPI::sum(ArrayView<const double>(sums, 4),
                        comm,
                        ArrayView<double>(sums, 4));
    // The decades of the differences: their digits are round-off.
    const auto decade = [](const double difference) {
      return std::pow(10., std::ceil(std::log10(difference + 1e-300)));
    };
    const double difference          = std::sqrt(sums[0] / sums[1]);
    const double diagonal_difference = std::sqrt(sums[2] / sums[3]);

    if (Utilities::MPI::this_mpi_process(comm) == 0)
      std::cout << name << ": " << dofs.velocity.n_dofs() << " velocity dofs, "
                << n_hanging << " of them hanging, "
                << assembler.corrected_cells() << " corrected cells"
                << std::endl;
    const bool ok = difference < 1e-12;
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      cellfront_tests::check(name
                               + ": matrix-free A x against the assembled "
                                 "matrix's, relative difference below "
                               + cellfront_tests::sci(decade(difference), 0)
                               + " (limit 1e-12)",
                             ok);
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      cellfront_tests::check(
        name
          + ": matrix-free diagonal against the assembled matrix's, relative "
            "difference below "
          + cellfront_tests::sci(decade(diagonal_difference), 0)
          + " (limit 1e-12)",
        diagonal_difference < 1e-12);

    // The multigrid's smoothing operator: on op's MatrixFree (shared), with
    // op's coefficients copied, before and after op's change (the copy then
    // recomputes the changed cells' diagonal parts). Both must be op's,
    // to the last bit.
    flow::MomentumOperator<dim> shared;
    shared.reinit(op);
    double largest = 0.;
    for (const double factor : {1., 2.})
      {
        op.set_coefficients(setup.material, 0., factor * c.alpha0 / dt);
        shared.copy_coefficients(op);
        typename flow::MomentumOperator<dim>::VectorType own, copied;
        op.initialize_dof_vector(own);
        op.initialize_dof_vector(copied);
        op.vmult(own, x_free);
        shared.vmult(copied, x_free);
        own -= copied;
        largest = std::max(largest, own.linfty_norm());
        op.compute_diagonal(dofs.velocity_constraints, own);
        shared.compute_diagonal(dofs.velocity_constraints, copied);
        own -= copied;
        largest = std::max(largest, own.linfty_norm());
      }
    const bool same_object = &shared.get_matrix_free() == &op.get_matrix_free();
    if (Utilities::MPI::this_mpi_process(comm) == 0)
      cellfront_tests::check(
        name + ": an operator on the same MatrixFree (shared: "
          + (same_object ? "yes" : "no")
          + ") with the coefficients copied, largest difference of A x and "
            "of the diagonal = "
          + cellfront_tests::sci(largest, 0) + " (exactly 0)",
        same_object && largest == 0.);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  compare<2>("2D, rho and mu functions of x",
             parameters(mesh_2d, functions_2d, periodic),
             nullptr);
  compare<2>("2D, a disk in plasma",
             parameters(mesh_2d, plasma, periodic),
             with_disk);
  compare<3>("3D, rho and mu functions of x",
             parameters(mesh_3d, functions_3d, periodic),
             nullptr);
  compare<2>("2D, do-nothing outlet, rho and mu functions of x",
             parameters(mesh_2d, functions_2d, do_nothing),
             nullptr);
  compare<2>("2D, do-nothing outlet, a disk across it in plasma",
             parameters(mesh_2d, plasma, do_nothing),
             with_disk_at_outlet);
  compare<3>("3D, do-nothing outlet, rho and mu functions of x",
             parameters(mesh_3d, functions_3d, do_nothing),
             nullptr);
  compare<3>("3D, bent cells, rho and mu functions of x",
             parameters(mesh_3d, functions_3d, periodic),
             nullptr,
             true);
}
