#include <cellfront/coupling/immersed_cells.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/lac/full_matrix.h>
#include <deal.II/lac/solver_cg.h>
#include <deal.II/lac/solver_control.h>
#include <deal.II/lac/trilinos_sparsity_pattern.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_values.h>

#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>

namespace cellfront
{
  namespace coupling
  {
    using namespace dealii;

    CouplingParameters::CouplingParameters()
      : ParameterAcceptor("/front coupling")
    {
      add_parameter("method",
                    method,
                    "regularized delta: the paper's cosine kernel (eq. 6) as "
                    "a quadrature over the finite-element cells, moment-"
                    "corrected. point evaluation: u_h(X) and point loads, no "
                    "regularization.",
                    this->prm,
                    Patterns::Selection("regularized delta|point evaluation"));
      add_parameter("kernel width factor",
                    kernel_width_factor,
                    "h_e of eq. (6) in units of the velocity node spacing of "
                    "the finest cells, h_cell / degree (Q2: half a cell). The "
                    "kernel reaches 2 h_e on each side of a marker.",
                    this->prm,
                    Patterns::Double(0.25, 8));
      add_parameter("quadrature points",
                    quadrature_points,
                    "Gauss points per direction and cell for the kernel "
                    "quadrature.",
                    this->prm,
                    Patterns::Integer(1, 10));
      add_parameter("indicator",
                    indicator,
                    "How rho and mu see the cells. smoothed distance: a "
                    "smoothed Heaviside of the signed distance to the front, "
                    "over 2 h_e on each side. sharp distance: the exact "
                    "inside/outside test at each quadrature point. poisson: "
                    "the paper's construction (Tryggvason), lap I = div G "
                    "with G = -sum_l D(x - x_l) n_l ds_l over the segments, "
                    "solved for a Q1 field each step and clipped to [0, 1].",
                    this->prm,
                    Patterns::Selection(
                      "smoothed distance|sharp distance|poisson"));
      add_parameter("band margin",
                    band_margin,
                    "Finest cells beyond the kernel support kept around every "
                    "front; the mesh is rebuilt when a marker has moved half "
                    "this far.",
                    this->prm,
                    Patterns::Double(0.5, 20));
      add_parameter(
        "conserve area",
        conserve_area,
        "After every step, move the markers of each front along their "
        "normals by one common distance that restores the front's reference "
        "area. The fluids are incompressible, but the interpolated velocity "
        "is divergence-free only to the discretization error, so without "
        "this a front loses about 0.1-1% of its area over a run "
        "(doc/capsule_shear.md, 'Area conservation').",
        this->prm);
      add_parameter("maximum area change",
                    maximum_area_change,
                    "Stop when a front's area differs from its reference area "
                    "by more than this fraction (with 'conserve area': after "
                    "one step, before the correction, so an unstable step is "
                    "still caught).",
                    this->prm,
                    Patterns::Double(0, 1));
    }



    template <int dim>
    ImmersedCells<dim>::ImmersedCells(std::vector<front::Cell<dim>> cells,
                                      const CouplingParameters     &parameters)
      : cell_list(std::move(cells))
      , parameters(parameters)
    {
      markers_at_remesh = all_markers();
    }



    template <int dim>
    void
    ImmersedCells<dim>::attach(const DoFHandler<dim> &velocity_dofs,
                               const unsigned int     degree,
                               const double           finest_cell,
                               const bool             periodic_in_x)
    {
      velocity_dofs_ptr = &velocity_dofs;
      periodic          = periodic_in_x;
      h_cell            = finest_cell;
      h_e               = parameters.kernel_width_factor * h_cell / degree;
      coupling          = std::make_unique<DeltaCoupling<dim>>(
        velocity_dofs,
        parameters.method == "regularized delta" ?
                   DeltaCoupling<dim>::Method::regularized_delta :
                   DeltaCoupling<dim>::Method::point_evaluation,
        h_e,
        parameters.quadrature_points);
    }



    template <int dim>
    std::vector<Point<dim>>
    ImmersedCells<dim>::all_markers() const
    {
      std::vector<Point<dim>> x;
      for (const auto &c : cell_list)
        {
          x.insert(x.end(),
                   c.membrane.positions().begin(),
                   c.membrane.positions().end());
          if (c.nucleus)
            x.insert(x.end(),
                     c.nucleus->positions().begin(),
                     c.nucleus->positions().end());
        }
      return x;
    }



    template <int dim>
    void
    ImmersedCells<dim>::set_all_markers(const std::vector<Point<dim>> &x)
    {
      auto next = x.begin();
      for (auto &c : cell_list)
        {
          const auto take = [&](front::Front<dim> &f) {
            f.set_positions(
              std::vector<Point<dim>>(next, next + f.n_markers()));
            next += f.n_markers();
          };
          take(c.membrane);
          if (c.nucleus)
            take(*c.nucleus);
        }
    }



    template <int dim>
    void
    ImmersedCells<dim>::enable_adhesion(
      const adhesion::AdhesionParameters &adhesion_parameters,
      const Units                        &units)
    {
      bond_kinetics = std::make_unique<adhesion::BondKinetics>(
        adhesion_parameters.bond_parameters());
      microvilli.clear();
      for (const auto &c : cell_list)
        microvilli.emplace_back(c.membrane,
                                adhesion_parameters.n_microvilli,
                                adhesion_parameters.depth_spacing_um * 1e-6,
                                *bond_kinetics,
                                units);
    }



    template <int dim>
    std::vector<adhesion::MicrovilliSummary>
    ImmersedCells<dim>::adhesion_summaries() const
    {
      std::vector<adhesion::MicrovilliSummary> s;
      for (unsigned int i = 0; i < microvilli.size(); ++i)
        s.push_back(microvilli[i].summary(cell_list[i].membrane));
      return s;
    }



    template <int dim>
    void
    ImmersedCells<dim>::add_adhesion_forces(
      std::vector<Tensor<1, dim>> &forces) const
    {
      unsigned int offset = 0;
      for (unsigned int i = 0; i < microvilli.size(); ++i)
        {
          microvilli[i].add_forces(cell_list[i].membrane, &forces[offset]);
          offset += cell_list[i].membrane.n_markers();
          if (cell_list[i].nucleus)
            offset += cell_list[i].nucleus->n_markers();
        }
    }



    template <int dim>
    std::vector<Tensor<1, dim>>
    ImmersedCells<dim>::adhesion_forces() const
    {
      std::vector<Tensor<1, dim>> forces(all_markers().size());
      add_adhesion_forces(forces);
      return forces;
    }



    template <int dim>
    std::vector<double>
    ImmersedCells<dim>::fluid_tangential_stress(
      const TrilinosWrappers::MPI::Vector &velocity,
      const double                         plasma_viscosity) const
    {
      // Probe points on the outward vertex normals (fronts are
      // counter-clockwise), kept inside the channel.
      std::vector<Point<dim>>     probes;
      std::vector<Tensor<1, dim>> normals, tangents;
      const double                offset    = 2. * h_e;
      const auto                  add_front = [&](const front::Front<dim> &f) {
        const unsigned int n = f.n_markers();
        for (unsigned int k = 0; k < n; ++k)
          {
            Tensor<1, dim> t = f.segment(k) / f.segment(k).norm()
                               + f.segment((k + n - 1) % n)
                                   / f.segment((k + n - 1) % n).norm();
            t /= t.norm();
            const Tensor<1, dim> normal({t[1], -t[0]});
            Point<dim>           x = f.positions()[k] + offset * normal;
            x[1] = std::max(x[1], 1e-3 * offset);
            probes.push_back(x);
            normals.push_back(normal);
            tangents.push_back(t);
          }
      };
      for (const auto &c : cell_list)
        {
          add_front(c.membrane);
          if (c.nucleus)
            add_front(*c.nucleus);
        }
      DeltaCoupling<dim> probe(*velocity_dofs_ptr,
                               DeltaCoupling<dim>::Method::point_evaluation,
                               h_e,
                               1);
      probe.reinit(probes);
      std::vector<Tensor<2, dim>> gradients;
      probe.interpolate_gradient(velocity, gradients);
      std::vector<double> stress(probes.size());
      for (unsigned int k = 0; k < probes.size(); ++k)
        stress[k] = plasma_viscosity * tangents[k]
                    * ((gradients[k] + transpose(gradients[k])) * normals[k]);
      return stress;
    }



    template <int dim>
    void
    ImmersedCells<dim>::prepare_step(
      const TrilinosWrappers::MPI::Vector &velocity)
    {
      markers_n = all_markers();
      coupling->reinit(markers_n);

      front::membrane_forces(cell_list, segment_tensions, marker_forces);
      add_adhesion_forces(marker_forces);
      coupling->interpolate(velocity, velocity_n);
    }



    template <int dim>
    void
    ImmersedCells<dim>::spread_forces(
      const AffineConstraints<double> &constraints,
      TrilinosWrappers::MPI::Vector   &rhs) const
    {
      coupling->spread(marker_forces, constraints, rhs);
    }



    template <int dim>
    void
    ImmersedCells<dim>::finish_step(
      const TrilinosWrappers::MPI::Vector &new_velocity,
      const double                         dt)
    {
      // Heun: predictor with u^n(X^n), corrector with u^{n+1}(X*).
      std::vector<Point<dim>> predicted(markers_n.size());
      for (unsigned int m = 0; m < markers_n.size(); ++m)
        predicted[m] = markers_n[m] + dt * velocity_n[m];
      coupling->reinit(predicted);
      coupling->interpolate(new_velocity, last_velocities);
      std::vector<Point<dim>> x(markers_n.size());
      for (unsigned int m = 0; m < markers_n.size(); ++m)
        {
          x[m] = markers_n[m] + 0.5 * dt * (velocity_n[m] + last_velocities[m]);
          for (unsigned int d = 0; d < dim; ++d)
            AssertThrow(std::isfinite(x[m][d]),
                        ExcMessage("a front marker position became "
                                   "non-finite."));
        }
      set_all_markers(x);
      for (unsigned int i = 0; i < cell_list.size(); ++i)
        {
          const auto check = [&](const front::Front<dim> &f,
                                 const std::string       &what) {
            AssertThrow(!f.self_intersecting(),
                        ExcMessage("the " + what + " of cell "
                                   + std::to_string(i)
                                   + " crossed itself (markers tangled): the "
                                     "time step is too large for this "
                                     "stiffness and mesh."));
            const double change = f.area() / f.reference_area() - 1.;
            AssertThrow(
              std::abs(change) <= parameters.maximum_area_change,
              ExcMessage("the area of the " + what + " of cell "
                         + std::to_string(i) + " changed by "
                         + std::to_string(100. * change)
                         + "%, more than front coupling/maximum area change = "
                         + std::to_string(100. * parameters.maximum_area_change)
                         + "%."));
          };
          check(cell_list[i].membrane, "membrane");
          if (cell_list[i].nucleus)
            check(*cell_list[i].nucleus, "nucleus");
        }
      // After the checks, so that a step that changes an area by more than
      // the allowed fraction still stops the run (the correction would hide
      // it).
      if (parameters.conserve_area)
        for (auto &c : cell_list)
          {
            c.membrane.restore_reference_area();
            if (c.nucleus)
              c.nucleus->restore_reference_area();
          }
      for (unsigned int i = 0; i < microvilli.size(); ++i)
        microvilli[i].advance(cell_list[i].membrane, dt);
    }



    namespace
    {
      /// Smoothed Heaviside of s over [-eps, eps] (eps = 0: sharp).
      double
      heaviside(const double s, const double eps)
      {
        if (s <= -eps)
          return 0.;
        if (s >= eps)
          return 1.;
        return 0.5 * (1. + s / eps + std::sin(M_PI * s / eps) / M_PI);
      }
    } // namespace



    template <int dim>
    void
    ImmersedCells<dim>::indicators(
      const typename Triangulation<dim>::active_cell_iterator &tria_cell,
      const std::vector<Point<dim>>                           &points,
      std::vector<double>                                     &cell,
      std::vector<double>                                     &nucleus) const
    {
      cell.assign(points.size(), 0.);
      nucleus.assign(points.size(), 0.);
      if (parameters.indicator == "poisson")
        {
          // Bilinear interpolation of the Q1 fields on the (axis-parallel,
          // rectangular) channel cells.
          Assert(indicator_space_valid, ExcInternalError());
          const typename DoFHandler<dim>::active_cell_iterator c(
            &tria_cell->get_triangulation(),
            tria_cell->level(),
            tria_cell->index(),
            indicator_dofs.get());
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
                  cell[q] += N[v] * vc[v];
                  nucleus[q] += N[v] * vn[v];
                }
            }
          return;
        }

      const double eps
        = parameters.indicator == "smoothed distance" ? 2. * h_e : 0.;
      const auto evaluate = [&](const front::Front<dim> &f,
                                std::vector<double>     &values) {
        const auto box = f.bounding_box();
        for (unsigned int q = 0; q < points.size(); ++q)
          {
            bool near = true;
            for (unsigned int d = 0; d < dim; ++d)
              near = near && points[q][d] >= box.first[d] - eps
                     && points[q][d] <= box.second[d] + eps;
            if (near)
              values[q]
                = std::min(1.,
                           values[q]
                             + heaviside(-f.signed_distance(points[q]), eps));
          }
      };
      for (const auto &c : cell_list)
        {
          evaluate(c.membrane, cell);
          if (c.nucleus)
            evaluate(*c.nucleus, nucleus);
        }
    }



    template <int dim>
    void
    ImmersedCells<dim>::setup_indicator_space()
    {
      const auto    &tria = velocity_dofs_ptr->get_triangulation();
      const MPI_Comm comm = velocity_dofs_ptr->get_communicator();
      if (!indicator_dofs)
        indicator_dofs = std::make_unique<DoFHandler<dim>>(tria);
      indicator_dofs->distribute_dofs(fe_indicator);
      const IndexSet owned = indicator_dofs->locally_owned_dofs();
      IndexSet       relevant;
      DoFTools::extract_locally_relevant_dofs(*indicator_dofs, relevant);

      // I = 0 on the walls (and the inlet and outlet unless periodic).
      indicator_constraints.clear();
      indicator_constraints.reinit(relevant);
      DoFTools::make_hanging_node_constraints(*indicator_dofs,
                                              indicator_constraints);
      for (const types::boundary_id id : {0, 1, 2, 3})
        if (!(periodic && id < 2))
          VectorTools::interpolate_boundary_values(
            *indicator_dofs,
            id,
            Functions::ZeroFunction<dim>(),
            indicator_constraints);
      if (periodic)
        DoFTools::make_periodicity_constraints(*indicator_dofs,
                                               0,
                                               1,
                                               0,
                                               indicator_constraints);
      indicator_constraints.close();

      TrilinosWrappers::SparsityPattern sp(owned, owned, relevant, comm);
      DoFTools::make_sparsity_pattern(*indicator_dofs,
                                      sp,
                                      indicator_constraints,
                                      false,
                                      Utilities::MPI::this_mpi_process(comm));
      sp.compress();
      indicator_matrix.reinit(sp);
      const QGauss<dim>                    quadrature(2);
      FEValues<dim>                        fe_values(fe_indicator,
                              quadrature,
                              update_gradients | update_JxW_values);
      const unsigned int                   n = fe_indicator.n_dofs_per_cell();
      FullMatrix<double>                   local(n, n);
      std::vector<types::global_dof_index> indices(n);
      for (const auto &cell : indicator_dofs->active_cell_iterators())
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
            indicator_constraints.distribute_local_to_global(local,
                                                             indices,
                                                             indicator_matrix);
          }
      indicator_matrix.compress(VectorOperation::add);
      indicator_preconditioner.initialize(indicator_matrix);
      cytoplasm_field.reinit(owned, relevant, comm);
      nucleus_field.reinit(owned, relevant, comm);
      indicator_space_valid = true;
    }



    template <int dim>
    void
    ImmersedCells<dim>::update_indicators()
    {
      if (parameters.indicator != "poisson")
        return;
      if (!indicator_space_valid)
        setup_indicator_space();
      const MPI_Comm comm  = velocity_dofs_ptr->get_communicator();
      const IndexSet owned = indicator_dofs->locally_owned_dofs();

      const auto solve =
        [&](const std::vector<const front::Front<dim> *> &fronts,
            TrilinosWrappers::MPI::Vector                &field) {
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
                *indicator_dofs,
                DeltaCoupling<dim>::Method::regularized_delta,
                h_e,
                parameters.quadrature_points);
              weights.reinit(x);
              weights.spread_gradient(G, indicator_constraints, rhs);
            }
          rhs.compress(VectorOperation::add);
          SolverControl control(1000, 1e-10 * rhs.l2_norm() + 1e-300);
          SolverCG<TrilinosWrappers::MPI::Vector> cg(control);
          cg.solve(indicator_matrix, solution, rhs, indicator_preconditioner);
          indicator_constraints.distribute(solution);
          for (const auto i : owned)
            solution(i) = std::clamp(static_cast<double>(solution(i)), 0., 1.);
          solution.compress(VectorOperation::insert);
          field = solution;
        };
      std::vector<const front::Front<dim> *> membranes, nuclei;
      for (const auto &c : cell_list)
        {
          membranes.push_back(&c.membrane);
          if (c.nucleus)
            nuclei.push_back(&*c.nucleus);
        }
      solve(membranes, cytoplasm_field);
      solve(nuclei, nucleus_field);
    }



    template <int dim>
    double
    ImmersedCells<dim>::band_width() const
    {
      return 2. * h_e + parameters.band_margin * h_cell;
    }



    template <int dim>
    bool
    ImmersedCells<dim>::mark_band(
      parallel::distributed::Triangulation<dim> &tria,
      const unsigned int                         min_level,
      const unsigned int                         max_level) const
    {
      const double w       = band_width();
      bool         flagged = false;
      for (const auto &cell : tria.active_cell_iterators())
        if (cell->is_locally_owned())
          {
            const Point<dim> centre  = cell->center();
            const double     reach   = w + 0.5 * cell->diameter();
            bool             in_band = false;
            const auto       near    = [&](const front::Front<dim> &f) {
              const auto box = f.bounding_box();
              for (unsigned int d = 0; d < dim; ++d)
                if (centre[d] < box.first[d] - reach
                    || centre[d] > box.second[d] + reach)
                  return false;
              return std::abs(f.signed_distance(centre)) <= reach;
            };
            for (const auto &c : cell_list)
              in_band = in_band || near(c.membrane)
                        || (c.nucleus && near(*c.nucleus));
            if (in_band && cell->level() < static_cast<int>(max_level))
              {
                cell->set_refine_flag();
                flagged = true;
              }
            else if (!in_band && cell->level() > static_cast<int>(min_level))
              {
                cell->set_coarsen_flag();
                flagged = true;
              }
          }
      return Utilities::MPI::logical_or(flagged, tria.get_communicator());
    }



    template <int dim>
    bool
    ImmersedCells<dim>::needs_remesh() const
    {
      const auto   x     = all_markers();
      const double limit = 0.5 * parameters.band_margin * h_cell;
      for (unsigned int m = 0; m < x.size(); ++m)
        if (x[m].distance(markers_at_remesh[m]) > limit)
          return true;
      return false;
    }



    template <int dim>
    void
    ImmersedCells<dim>::band_rebuilt()
    {
      markers_at_remesh = all_markers();
    }

    template class ImmersedCells<2>;
  } // namespace coupling
} // namespace cellfront
