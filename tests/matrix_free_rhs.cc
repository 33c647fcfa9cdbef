// The step's right-hand sides without a matrix (flow/matrix_free_rhs.h)
// against the assembled ones, on the meshes and materials of
// tests/momentum_operator.cc (hanging nodes across the middle half; rho and
// mu smooth functions of x, or a disk of other rho and mu in plasma; a
// Poiseuille inlet, whose Dirichlet values enter the momentum right-hand
// side through A u_D, and a do-nothing outlet, or a periodic pair), for a
// BDF2 step with explicit convection, a body force and history fields with
// values at every dof that satisfy their constraints, as the solver's do:
// - the momentum right-hand side against MomentumAssembler's, on every
//   locally owned row: both integrate the same terms on the same Gauss
//   points, so they agree to round-off (limit 1e-12);
// - the pressure increment and the new pressure (rotational form) of
//   PressureProjection::project() with the divergence terms from
//   MatrixFreeRhs against the assembled ones: right-hand sides equal to
//   round-off give CG iterates equal to about the condition number times
//   round-off (limit 1e-10 at these ~1e3 dofs).

#include <cellfront/flow/flow_dofs.h>
#include <cellfront/flow/matrix_free_rhs.h>
#include <cellfront/flow/momentum_assembler.h>
#include <cellfront/flow/momentum_matrix.h>
#include <cellfront/flow/momentum_operator.h>
#include <cellfront/flow/pressure_projection.h>
#include <cellfront/flow/time_history.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_acceptor.h>
#include <deal.II/base/timer.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/fe/mapping_q1.h>

#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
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
  const char *explicit_rotational = R"(subsection flow solver
  set convection      = explicit
  set pressure update = rotational
end
)";

  // A smooth field of `components` components, one of several by `seed`.
  template <int dim>
  class Field : public Function<dim>
  {
  public:
    Field(const unsigned int components, const double seed)
      : Function<dim>(components)
      , seed(seed)
    {}
    double
    value(const Point<dim> &p, const unsigned int component) const override
    {
      double s = seed + 0.3 * component;
      for (unsigned int d = 0; d < dim; ++d)
        s += (1.1 + 0.4 * d + 0.2 * component) * p[d];
      return std::sin(s) + 0.2 * p[0] * p[dim - 1];
    }

  private:
    const double seed;
  };

  // The relative l2 difference of a and b on the locally owned entries.
  double
  relative_difference(const flow::TimeHistory::VectorType &a,
                      const flow::TimeHistory::VectorType &b)
  {
    flow::TimeHistory::VectorType d(a);
    d -= b;
    return d.l2_norm() / (a.l2_norm() + 1e-300);
  }

  // The decade of a difference, at least `floor`: below it the digits are
  // round-off, which would differ from machine to machine.
  std::string
  decade(const double difference, const double floor)
  {
    return cellfront_tests::sci(
      std::max(floor,
               std::pow(10., std::ceil(std::log10(difference + 1e-300)))),
      0);
  }

  template <int dim>
  void
  compare(const std::string &name,
          const std::string &parameters,
          typename flow::MaterialModel<dim>::CellFluids (*add_cells)(
            flow::MaterialModel<dim> &))
  {
    const MPI_Comm comm = MPI_COMM_WORLD;
    ParameterAcceptor::prm.clear();
    cellfront_tests::FlowSetupOf<dim>         setup(parameters.c_str());
    parallel::distributed::Triangulation<dim> triangulation(comm);
    make_channel(setup, triangulation, false);
    typename flow::MaterialModel<dim>::CellFluids cell_fluids;
    if (add_cells)
      cell_fluids = add_cells(setup.material);

    flow::FlowDoFs<dim> dofs(triangulation,
                             setup.boundary_conditions,
                             setup.flow_parameters.velocity_degree);
    const double        time = 0.3;
    dofs.distribute(time);

    // A BDF2 step of length dt from history fields with values everywhere.
    const double           dt = 0.01;
    flow::StepCoefficients c{1.5, -2., 0.5, 2., -1., 4. / 3., -1. / 3., false};
    flow::TimeHistory      history;
    history.reinit(dofs.velocity_owned,
                   dofs.velocity_relevant,
                   dofs.pressure_owned,
                   dofs.pressure_relevant,
                   comm);
    // Each field satisfies its constraints, as the solver's history does
    // (the kernels read a periodic dof's value from its partner's).
    const auto interpolate = [&](const DoFHandler<dim>           &dof_handler,
                                 const IndexSet                  &owned,
                                 const AffineConstraints<double> &constraints,
                                 const Function<dim>             &field,
                                 flow::TimeHistory::VectorType   &ghosted) {
      flow::TimeHistory::VectorType v(owned, comm);
      VectorTools::interpolate(dof_handler, field, v);
      constraints.distribute(v);
      ghosted = v;
    };
    interpolate(dofs.velocity,
                dofs.velocity_owned,
                dofs.velocity_constraints,
                Field<dim>(dim, 0.1),
                history.velocity_n);
    interpolate(dofs.velocity,
                dofs.velocity_owned,
                dofs.velocity_constraints,
                Field<dim>(dim, 0.5),
                history.velocity_nm1);
    interpolate(dofs.pressure,
                dofs.pressure_owned,
                dofs.pressure_constraints,
                Field<dim>(1, 0.9),
                history.pressure_n);
    interpolate(dofs.pressure,
                dofs.pressure_owned,
                dofs.increment_constraints,
                Field<dim>(1, 1.3),
                history.increment_n);
    interpolate(dofs.pressure,
                dofs.pressure_owned,
                dofs.increment_constraints,
                Field<dim>(1, 1.7),
                history.increment_nm1);
    Field<dim> body_force(dim, 2.1);

    TimerOutput               timer(comm,
                      std::cout,
                      TimerOutput::never,
                      TimerOutput::wall_times);
    flow::MomentumMatrix<dim> matrix(dofs);
    matrix.reinit(setup.material.constant_background());
    flow::MomentumAssembler<dim>  assembler(dofs,
                                           setup.flow_parameters,
                                           setup.material,
                                           &body_force,
                                           timer);
    flow::TimeHistory::VectorType assembled(dofs.velocity_owned, comm),
      matrix_free(dofs.velocity_owned, comm);
    assembler.assemble(false, c, dt, time, history, {}, matrix, assembled);

    flow::MomentumOperator<dim> op;
    op.reinit(MappingQ1<dim>(),
              dofs.velocity,
              dofs.velocity_constraints,
              setup.boundary_conditions.do_nothing_sides(),
              {{&dofs.pressure, &dofs.increment_constraints},
               {&dofs.pressure, &dofs.pressure_constraints}});
    op.set_coefficients(setup.material, time, c.alpha0 / dt);
    flow::MatrixFreeRhs<dim> rhs;
    rhs
      .momentum(op, dofs, c, dt, time, history, true, &body_force, matrix_free);
    const double momentum_difference
      = relative_difference(assembled, matrix_free);
    const double density_difference
      = std::abs(op.minimal_density() - assembler.minimal_density())
        / assembler.minimal_density();

    // The projection of u^n, both ways.
    flow::PressureProjection<dim> projection(dofs,
                                             setup.flow_parameters,
                                             setup.material,
                                             timer);
    projection.reinit();
    flow::TimeHistory::VectorType phi[2], pressure[2];
    const double factor = -c.alpha0 * assembler.minimal_density() / dt;
    projection.project(history.velocity_n,
                       factor,
                       time,
                       history.pressure_n,
                       phi[0],
                       pressure[0]);
    projection.project(
      history.velocity_n,
      factor,
      time,
      history.pressure_n,
      phi[1],
      pressure[1],
      [&](const flow::TimeHistory::VectorType &u,
          const double                         f,
          flow::TimeHistory::VectorType       &increment_rhs,
          flow::TimeHistory::VectorType       *rotational_rhs) {
        rhs.divergence(op, dofs, u, f, increment_rhs, rotational_rhs);
      });
    const double increment_difference = relative_difference(phi[0], phi[1]);
    const double pressure_difference
      = relative_difference(pressure[0], pressure[1]);

    if (Utilities::MPI::this_mpi_process(comm) != 0)
      return;
    std::cout << name << ": " << dofs.velocity.n_dofs() << " velocity dofs, "
              << dofs.pressure.n_dofs() << " pressure dofs" << std::endl;
    cellfront_tests::check(name
                             + ": matrix-free momentum right-hand side "
                               "against the assembled one, relative "
                               "difference below "
                             + decade(momentum_difference, 1e-13)
                             + " (limit 1e-12)",
                           momentum_difference < 1e-12);
    cellfront_tests::check(name
                             + ": smallest density at a quadrature point, "
                               "relative difference below "
                             + decade(density_difference, 1e-15)
                             + " (limit 1e-14)",
                           density_difference < 1e-14);
    cellfront_tests::check(name
                             + ": pressure increment with the matrix-free "
                               "divergence terms, relative difference below "
                             + decade(increment_difference, 1e-12)
                             + " (limit 1e-10)",
                           increment_difference < 1e-10);
    cellfront_tests::check(name
                             + ": new pressure (rotational form) with them, "
                               "relative difference below "
                             + decade(pressure_difference, 1e-12)
                             + " (limit 1e-10)",
                           pressure_difference < 1e-10);
  }
} // namespace

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  compare<2>("2D, rho and mu functions of x, periodic",
             parameters(mesh_2d, functions_2d, periodic, explicit_rotational),
             nullptr);
  compare<2>("2D, a disk in plasma, Poiseuille inlet",
             parameters(mesh_2d, plasma, do_nothing, explicit_rotational),
             with_disk);
  compare<3>("3D, rho and mu functions of x, periodic",
             parameters(mesh_3d, functions_3d, periodic, explicit_rotational),
             nullptr);
  compare<3>("3D, rho and mu functions of x, Poiseuille inlet",
             parameters(mesh_3d, functions_3d, do_nothing, explicit_rotational),
             nullptr);
}
