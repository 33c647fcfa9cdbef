// The copies between Trilinos layouts of flow/owned_values.h against
// TrilinosWrappers' assignment, which they replace: a Q2 vector field on a
// 3D mesh with hanging nodes, each dof holding a value made from its global
// index, on one rank and on two (where the ghosted map is not the owned one
// with ghosts appended). Every comparison is exact: the copies move values,
// they compute none. Then CachedImport builds one import for repeated copies
// between the same layouts, and a new one when the mesh changes.
#include <cellfront/flow/owned_values.h>

#include <deal.II/base/index_set.h>
#include <deal.II/base/mpi.h>

#include <deal.II/lac/la_parallel_vector.h>
#include <deal.II/lac/trilinos_vector.h>

#include <deal.II/grid/grid_generator.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_handler.h>
#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>

#include <cmath>
#include <iostream>

#include "tests.h"

using namespace dealii;
using cellfront_tests::check;
using TrilinosVector = TrilinosWrappers::MPI::Vector;

namespace
{
  /// The largest |a_i - b_i| over the locally stored entries (owned and
  /// ghosts), the maximum over the ranks.
  double
  largest_difference(const TrilinosVector &a,
                     const TrilinosVector &b,
                     const IndexSet       &dofs)
  {
    double d = 0.;
    for (const auto i : dofs)
      d = std::max(d, std::abs(a(i) - b(i)));
    return Utilities::MPI::max(d, MPI_COMM_WORLD);
  }



  /// Values that differ at every dof, from the time `t` and the index.
  void
  fill(TrilinosVector &owned, const double t)
  {
    for (const auto i : owned.locally_owned_elements())
      owned(i) = std::sin(0.001 * i + t) + 1e-3 * i;
    owned.compress(VectorOperation::insert);
  }



  void
  compare(const DoFHandler<3> &dofs, cellfront::flow::CachedImport &import)
  {
    const IndexSet owned    = dofs.locally_owned_dofs();
    const IndexSet relevant = DoFTools::extract_locally_relevant_dofs(dofs);
    const MPI_Comm comm     = MPI_COMM_WORLD;

    TrilinosVector source(owned, comm);
    fill(source, 0.);
    TrilinosVector ghosted(owned, relevant, comm);
    ghosted = source;

    // Ghosted -> owned, against the assignment.
    TrilinosVector by_assignment(owned, comm), by_copy(owned, comm);
    by_assignment = ghosted;
    cellfront::flow::copy_owned_values(ghosted, by_copy);
    std::cout << "owned values of the ghosted vector, largest difference: "
              << largest_difference(by_assignment, by_copy, owned) << std::endl;
    check("owned values copied from the ghosted vector are its values",
          largest_difference(by_assignment, by_copy, owned) == 0.);

    // Into a deal.II vector, from an owned and a ghosted Trilinos vector.
    LinearAlgebra::distributed::Vector<double> plain(owned, comm);
    cellfront::flow::copy_owned_values(source, plain);
    double d = 0.;
    for (const auto i : owned)
      d = std::max(d, std::abs(plain(i) - source(i)));
    cellfront::flow::copy_owned_values(ghosted, plain);
    for (const auto i : owned)
      d = std::max(d, std::abs(plain(i) - source(i)));
    d = Utilities::MPI::max(d, comm);
    std::cout << "owned values into a deal.II vector, largest difference: " << d
              << std::endl;
    check("owned values copied into a deal.II vector", d == 0.);

    // Owned -> ghosted three times, the source changing, one import kept.
    const unsigned int builds_before = import.n_builds();
    TrilinosVector     target(ghosted), expected(ghosted);
    double             largest = 0.;
    for (unsigned int k = 0; k < 3; ++k)
      {
        fill(source, k + 1.);
        expected = source;
        import.copy(source, target);
        largest
          = std::max(largest, largest_difference(expected, target, relevant));
      }
    std::cout << "owned to ghosted, three copies: largest difference "
              << largest << ", imports built "
              << import.n_builds() - builds_before << std::endl;
    check("owned to ghosted copies equal the assignment, ghosts included",
          largest == 0.);
    // On one rank the ghosted layout is the owned one: a plain copy.
    const bool same_layout
      = Utilities::MPI::min(relevant == owned ? 1u : 0u, comm) == 1;
    const unsigned int expected_builds = same_layout ? 0 : 1;
    check("three copies between the same layouts build "
            + std::to_string(expected_builds) + " import(s) ("
            + std::to_string(import.n_builds() - builds_before) + ")",
          import.n_builds() - builds_before == expected_builds);
  }
} // namespace



int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  // One rank prints.
  if (Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) != 0)
    std::cout.setstate(std::ios::failbit);
  parallel::distributed::Triangulation<3> triangulation(MPI_COMM_WORLD);
  GridGenerator::subdivided_hyper_rectangle(triangulation,
                                            {4, 2, 2},
                                            Point<3>(),
                                            Point<3>(2., 1., 1.));
  triangulation.refine_global(1);
  // Hanging nodes: the cells of the first half refined once more.
  for (const auto &cell : triangulation.active_cell_iterators())
    if (cell->is_locally_owned() && cell->center()[0] < 1.)
      cell->set_refine_flag();
  triangulation.execute_coarsening_and_refinement();

  const FESystem<3>             fe(FE_Q<3>(2), 3);
  DoFHandler<3>                 dofs(triangulation);
  cellfront::flow::CachedImport import;
  dofs.distribute_dofs(fe);
  std::cout << "mesh 1: " << dofs.n_dofs() << " dofs" << std::endl;
  compare(dofs, import);

  // A new mesh: the kept import no longer fits, copy() builds another.
  for (const auto &cell : triangulation.active_cell_iterators())
    if (cell->is_locally_owned() && cell->center()[0] > 1.5)
      cell->set_refine_flag();
  triangulation.execute_coarsening_and_refinement();
  dofs.distribute_dofs(fe);
  std::cout << "mesh 2: " << dofs.n_dofs() << " dofs" << std::endl;
  compare(dofs, import);
  const unsigned int n_ranks = Utilities::MPI::n_mpi_processes(MPI_COMM_WORLD);
  check("an import per mesh on two ranks, none on one ("
          + std::to_string(import.n_builds()) + " built in all)",
        import.n_builds() == (n_ranks > 1 ? 2u : 0u));
}
