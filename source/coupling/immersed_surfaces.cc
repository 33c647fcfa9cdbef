#include <cellfront/adhesion/cell_adhesion.h>
#include <cellfront/coupling/immersed_surfaces.h>
#include <cellfront/front/semi_implicit_membrane.h>
#include <cellfront/front/surface_stiffness.h>

#include <deal.II/base/array_view.h>
#include <deal.II/base/exceptions.h>
#include <deal.II/base/mpi.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace cellfront
{
  namespace coupling
  {
    using namespace dealii;

    ImmersedSurfaces::ImmersedSurfaces(
      std::vector<front::SurfaceCell> cells,
      const CouplingParameters       &parameters,
      const DoFHandler<3>            &velocity_dofs,
      const unsigned int              degree,
      const double                    finest_cell,
      const std::pair<double, double> viscosities)
      : cell_list(std::move(cells))
      , parameters(parameters)
      , communicator(velocity_dofs.get_communicator())
      , share{Utilities::MPI::this_mpi_process(communicator),
              Utilities::MPI::n_mpi_processes(communicator)}
      , delta_kernel(create_delta_kernel(parameters.kernel))
      // The kernel width as ImmersedFronts: h_e = factor h / degree.
      , coupling(std::make_unique<DeltaCoupling<3>>(
          velocity_dofs,
          parameters.method == "regularized delta" ?
            DeltaCoupling<3>::Method::regularized_delta :
            DeltaCoupling<3>::Method::point_evaluation,
          parameters.kernel_width_factor * finest_cell / degree,
          parameters.quadrature_points,
          delta_kernel))
      , finest_cell(finest_cell)
      , viscosities(viscosities)
    {
      coupling->set_finer_cell_quadrature(
        finest_cell,
        parameters.finer_cell_quadrature_points);
    }



    void
    ImmersedSurfaces::set_all_markers(const std::vector<Point<3>> &x)
    {
      auto next = x.begin();
      front::for_each_surface(cell_list, [&next](front::ElasticSurface &s) {
        const unsigned int n = s.membrane.n_vertices();
        s.membrane.set_positions(std::vector<Point<3>>(next, next + n));
        next += n;
      });
      force_cache.markers_moved();
    }



    void
    ImmersedSurfaces::restore(const State &saved)
    {
      cell_list          = saved.cells;
      last_spread_forces = saved.last_spread_forces;
      force_cache.markers_moved();
    }



    void
    ImmersedSurfaces::begin_step(const VectorType &velocity)
    {
      heun.begin(*coupling, markers(), velocity);
    }



    void
    ImmersedSurfaces::update_forces(const adhesion::CellAdhesion<3> *adhesion)
    {
      if (force_cache.current(adhesion))
        return;
      // Each rank its share of the triangles and hinges; one sum.
      std::vector<Tensor<1, 3>> elastic
        = front::surface_forces(cell_list, share);
      if (share.n_parts > 1 && !elastic.empty())
        Utilities::MPI::sum(
          ArrayView<const double>(&elastic[0][0], 3 * elastic.size()),
          communicator,
          ArrayView<double>(&elastic[0][0], 3 * elastic.size()));
      force_cache.update(cell_list,
                         markers(),
                         elastic,
                         adhesion,
                         bond_forces,
                         vertex_forces);
    }



    ImmersedSurfaces::MembraneBounds
    ImmersedSurfaces::membrane_bounds() const
    {
      MembraneBounds bounds;
      front::for_each_surface(cell_list, [&](const front::ElasticSurface &s) {
        bounds.stiffest.push_back(front::stiffest_triangle(s, share));
        bounds.shortest_edge.push_back(s.membrane.shortest_edge(share));
      });
      if (share.n_parts > 1)
        {
          Utilities::MPI::max(bounds.stiffest, communicator, bounds.stiffest);
          Utilities::MPI::min(bounds.shortest_edge,
                              communicator,
                              bounds.shortest_edge);
        }
      return bounds;
    }



    void
    ImmersedSurfaces::forces_for_step(const double                     dt,
                                      const adhesion::CellAdhesion<3> *adhesion)
    {
      AssertThrow(force_cache.at_markers(),
                  ExcMessage("update_forces() was not called for these "
                             "markers."));
      step_forces_markers = force_cache.markers();
      if (parameters.membrane_force == CouplingParameters::explicit_force)
        return;
      const std::vector<Tensor<1, 3>> &velocity_n = heun.start_velocity();
      AssertDimension(velocity_n.size(), vertex_forces.size());
      // Before the first step (and after a change of membranes) there is no
      // last force: dX = dt U^n.
      const bool have_last = last_spread_forces.size() == vertex_forces.size();
      step_forces.resize(vertex_forces.size());
      unsigned int first = 0;
      const auto   add   = [&](const front::ElasticSurface              &s,
                           const double                              viscosity,
                           const std::vector<front::PointSpring<3>> &springs) {
        const unsigned int n = s.membrane.n_vertices();
        // A point force spread over the kernel moves its vertex by about
        // F / (mu h): the mobility of the stiff modes is below that.
        const double dt_m
          = dt / (parameters.mobility_constant * viscosity * finest_cell);
        front::SurfaceStiffness stiffness(s.membrane,
                                          *s.reference,
                                          *s.law,
                                          share);
        stiffness.sum_over_ranks(communicator);
        const auto slice = [first, n](const std::vector<Tensor<1, 3>> &v) {
          return make_array_view(v.cbegin() + first, v.cbegin() + first + n);
        };
        const std::vector<Tensor<1, 3>> forces = front::linearized_forces<3>(
          front::StiffnessWithSprings<3, front::SurfaceStiffness>{stiffness,
                                                                  springs},
          slice(velocity_n),
          slice(vertex_forces),
          have_last ? slice(last_spread_forces) :
                          ArrayView<const Tensor<1, 3>>(),
          dt,
          std::vector<double>(n, dt_m));
        std::copy(forces.begin(), forces.end(), step_forces.begin() + first);
        first += n;
      };
      for (unsigned int i = 0; i < cell_list.size(); ++i)
        {
          const auto &c = cell_list[i];
          add(c,
              viscosities.first,
              adhesion && parameters.semi_implicit_bonds ?
                adhesion->springs(cell_list, i) :
                std::vector<front::PointSpring<3>>());
          if (c.nucleus)
            add(*c.nucleus, viscosities.second, {});
        }
    }



    void
    ImmersedSurfaces::spread_forces(
      const AffineConstraints<double> &constraints,
      VectorType                      &rhs) const
    {
      Assert(step_forces_markers == static_cast<long>(force_cache.markers()),
             ExcMessage("forces_for_step() was not called for these "
                        "markers."));
      coupling->spread(parameters.membrane_force
                           == CouplingParameters::explicit_force ?
                         vertex_forces :
                         step_forces,
                       constraints,
                       rhs);
    }



    void
    ImmersedSurfaces::move_markers(const VectorType &new_velocity,
                                   const double      dt)
    {
      set_all_markers(
        heun.move(*coupling, new_velocity, dt, "membrane vertex"));
      if (parameters.membrane_force == CouplingParameters::semi_implicit_force)
        last_spread_forces = step_forces;
      // Every surface, and its cell (for messages).
      std::vector<front::ElasticSurface *> surfaces;
      std::vector<unsigned int>            cell_of;
      for (unsigned int i = 0; i < cell_list.size(); ++i)
        {
          surfaces.push_back(&cell_list[i]);
          cell_of.push_back(i);
          if (cell_list[i].nucleus)
            {
              surfaces.push_back(&*cell_list[i].nucleus);
              cell_of.push_back(i);
            }
        }
      const auto name = [&](const unsigned int i) {
        const unsigned int c = cell_of[i];
        return std::string(surfaces[i] == &cell_list[c] ? "the membrane" :
                                                          "the nucleus")
               + " of cell " + std::to_string(c);
      };
      // A triangle folded over when its normal turns against the mean of its
      // vertices' normals.
      const auto check_folds = [&](const unsigned int i) {
        const auto &s       = surfaces[i]->membrane;
        const auto  normals = s.vertex_normals();
        for (unsigned int t = 0; t < s.n_triangles(); ++t)
          {
            const auto  &v = s.connectivity()[t];
            const double folded
              = s.area_normal(t)
                * (normals[v[0]] + normals[v[1]] + normals[v[2]]);
            AssertThrow(folded > 0,
                        ExcMessage(name(i) + " folded (triangle "
                                   + std::to_string(t)
                                   + " turned over): the time step is too "
                                     "large for this stiffness and mesh, or "
                                     "the mesh too coarse for the membrane's "
                                     "creases (doc/detachment_3d.md)."));
          }
      };
      for (unsigned int i = 0; i < surfaces.size(); ++i)
        {
          check_folds(i);
          const double change
            = surfaces[i]->membrane.volume() / surfaces[i]->reference_volume
              - 1.;
          largest_drift = std::max(largest_drift, std::abs(change));
          AssertThrow(std::abs(change) <= parameters.maximum_area_change,
                      ExcMessage(
                        "the volume inside " + name(i) + " changed by "
                        + std::to_string(100. * change)
                        + "%, more than front coupling/maximum area change = "
                        + std::to_string(100. * parameters.maximum_area_change)
                        + "% (in 3D it bounds the volume change)."));
        }
      if (parameters.conserve_area)
        {
          for (auto *s : surfaces)
            s->membrane.restore_volume(s->reference_volume);
          force_cache.markers_moved();
          // The correction moves every vertex a little along its normal: a
          // triangle on the edge of folding can turn over there, and a state
          // that passes must be one a retried step can continue from.
          for (unsigned int i = 0; i < surfaces.size(); ++i)
            check_folds(i);
        }
    }
  } // namespace coupling
} // namespace cellfront
