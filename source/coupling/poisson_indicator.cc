#include <cellfront/coupling/delta_coupling.h>
#include <cellfront/coupling/poisson_indicator.h>

#include <deal.II/base/quadrature_lib.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/numerics/vector_tools.h>

#include <algorithm>

namespace cellfront
{
  namespace coupling
  {
    using namespace dealii;

    template <int dim>
    PoissonIndicator<dim>::PoissonIndicator(const IndicatorSetup<dim> &setup)
      : setup(setup)
      , dofs(*setup.triangulation)
    {
      mesh_changed = setup.triangulation->signals.any_change.connect([this]() {
        space_valid = false;
      });
    }



    template <int dim>
    PoissonIndicator<dim>::~PoissonIndicator()
    {
      mesh_changed.disconnect();
    }



    template <int dim>
    void
    PoissonIndicator<dim>::setup_space()
    {
      const MPI_Comm comm = dofs.get_communicator();
      dofs.distribute_dofs(fe);
      const IndexSet owned = dofs.locally_owned_dofs();
      IndexSet       relevant;
      DoFTools::extract_locally_relevant_dofs(dofs, relevant);

      // I = 0 on the walls (and the inlet and outlet unless periodic).
      constraints.clear();
      constraints.reinit(relevant);
      DoFTools::make_hanging_node_constraints(dofs, constraints);
      for (const types::boundary_id id :
           setup.triangulation->get_boundary_ids())
        if (!(setup.periodic_in_x && id < 2))
          VectorTools::interpolate_boundary_values(
            dofs,
            id,
            Functions::ZeroFunction<dim>(),
            constraints);
      if (setup.periodic_in_x)
        DoFTools::make_periodicity_constraints(dofs, 0, 1, 0, constraints);
      constraints.close();

      TrilinosWrappers::SparsityPattern sp(owned, owned, relevant, comm);
      DoFTools::make_sparsity_pattern(dofs,
                                      sp,
                                      constraints,
                                      false,
                                      Utilities::MPI::this_mpi_process(comm));
      sp.compress();
      matrix.reinit(sp);
      const QGauss<dim>                    quadrature(2);
      FEValues<dim>                        fe_values(fe,
                              quadrature,
                              update_gradients | update_JxW_values);
      const unsigned int                   n = fe.n_dofs_per_cell();
      FullMatrix<double>                   local(n, n);
      std::vector<types::global_dof_index> indices(n);
      for (const auto &cell : dofs.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            fe_values.reinit(cell);
            local = 0;
            for (unsigned int q = 0; q < quadrature.size(); ++q)
              for (unsigned int i = 0; i < n; ++i)
                for (unsigned int j = 0; j < n; ++j)
                  local(i, j) += fe_values.shape_grad(i, q)
                                 * fe_values.shape_grad(j, q)
                                 * fe_values.JxW(q);
            cell->get_dof_indices(indices);
            constraints.distribute_local_to_global(local, indices, matrix);
          }
      matrix.compress(VectorOperation::add);
      preconditioner.initialize(matrix);
      cytoplasm_field.reinit(owned, relevant, comm);
      nucleus_field.reinit(owned, relevant, comm);
      space_valid = true;
    }



    template <int dim>
    void
    PoissonIndicator<dim>::solve(
      const std::vector<const front::Front<dim> *> &fronts,
      TrilinosWrappers::MPI::Vector                &field)
    {
      const MPI_Comm comm  = dofs.get_communicator();
      const IndexSet owned = dofs.locally_owned_dofs();
      // Segment midpoints carry G_l = -n_l ds_l (n outward).
      std::vector<Point<dim>>     x;
      std::vector<Tensor<1, dim>> G;
      for (const auto *f : fronts)
        for (unsigned int k = 0; k < f->n_markers(); ++k)
          {
            const Tensor<1, dim> s = f->segment(k);
            x.push_back(f->positions()[k] + 0.5 * s);
            G.push_back(Tensor<1, dim>({-s[1], s[0]}));
          }
      TrilinosWrappers::MPI::Vector rhs(owned, comm), solution(owned, comm);
      if (!x.empty())
        {
          DeltaCoupling<dim> weights(
            dofs,
            DeltaCoupling<dim>::Method::regularized_delta,
            setup.kernel_width,
            setup.quadrature_points,
            setup.kernel ? setup.kernel : create_delta_kernel("cosine"));
          weights.reinit(x);
          weights.spread_gradient(G, constraints, rhs);
        }
      rhs.compress(VectorOperation::add);
      SolverControl control(1000, 1e-10 * rhs.l2_norm() + 1e-300);
      SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
      cg.solve(matrix, solution, rhs, preconditioner);
      constraints.distribute(solution);
      for (const auto i : owned)
        solution(i) = std::clamp(static_cast<double>(solution(i)), 0., 1.);
      solution.compress(VectorOperation::insert);
      field = solution;
    }



    template <int dim>
    void
    PoissonIndicator<dim>::update(const Cells &cells)
    {
      if (!space_valid)
        setup_space();
      std::vector<const front::Front<dim> *> membranes, nuclei;
      for (const auto &c : cells)
        {
          membranes.push_back(&c.membrane);
          if (c.nucleus)
            nuclei.push_back(&*c.nucleus);
        }
      solve(membranes, cytoplasm_field);
      solve(nuclei, nucleus_field);
    }



    template <int dim>
    void
    PoissonIndicator<dim>::values(const CellIterator            &tria_cell,
                                  const std::vector<Point<dim>> &points,
                                  std::vector<double>           &cytoplasm,
                                  std::vector<double>           &nucleus) const
    {
      Assert(space_valid,
             ExcMessage("PoissonIndicator::update() not called "
                        "since the mesh changed."));
      cytoplasm.assign(points.size(), 0.);
      nucleus.assign(points.size(), 0.);
      // Bilinear interpolation of the Q1 fields on the (axis-parallel,
      // rectangular) channel cells.
      const typename DoFHandler<dim>::active_cell_iterator c(
        &tria_cell->get_triangulation(),
        tria_cell->level(),
        tria_cell->index(),
        &dofs);
      const Point<dim> lo = c->vertex(0), hi = c->vertex(3);
      double           vc[4], vn[4];
      for (unsigned int v = 0; v < 4; ++v)
        {
          vc[v] = cytoplasm_field(c->vertex_dof_index(v, 0));
          vn[v] = nucleus_field(c->vertex_dof_index(v, 0));
        }
      for (unsigned int q = 0; q < points.size(); ++q)
        {
          const double x = (points[q][0] - lo[0]) / (hi[0] - lo[0]);
          const double y = (points[q][1] - lo[1]) / (hi[1] - lo[1]);
          const double N[4]
            = {(1 - x) * (1 - y), x * (1 - y), (1 - x) * y, x * y};
          for (unsigned int v = 0; v < 4; ++v)
            {
              cytoplasm[q] += N[v] * vc[v];
              nucleus[q] += N[v] * vn[v];
            }
        }
    }

    template class PoissonIndicator<2>;
  } // namespace coupling
} // namespace cellfront
