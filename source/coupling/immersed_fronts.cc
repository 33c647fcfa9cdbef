#include <cellfront/adhesion/cell_adhesion.h>
#include <cellfront/coupling/immersed_fronts.h>
#include <cellfront/front/bending.h>
#include <cellfront/front/segment_stiffness.h>
#include <cellfront/front/semi_implicit_membrane.h>

#include <deal.II/base/exceptions.h>

#include <cmath>

namespace cellfront
{
  namespace coupling
  {
    using namespace dealii;

    template <int dim>
    ImmersedFronts<dim>::ImmersedFronts(
      std::vector<front::Cell<dim>>   cells,
      const CouplingParameters       &parameters,
      const DoFHandler<dim>          &velocity_dofs,
      const unsigned int              degree,
      const double                    finest_cell,
      const std::pair<double, double> mean_viscosities)
      : cell_list(std::move(cells))
      , parameters(parameters)
      , h_e(parameters.kernel_width_factor * finest_cell / degree)
      , delta_kernel(create_delta_kernel(parameters.kernel))
      , coupling(std::make_unique<DeltaCoupling<dim>>(
          velocity_dofs,
          parameters.method == "regularized delta" ?
            DeltaCoupling<dim>::Method::regularized_delta :
            DeltaCoupling<dim>::Method::point_evaluation,
          h_e,
          parameters.quadrature_points,
          delta_kernel))
      , finest_cell(finest_cell)
      , mean_viscosities(mean_viscosities)
    {
      coupling->set_finer_cell_quadrature(
        finest_cell,
        parameters.finer_cell_quadrature_points);
    }



    template <int dim>
    void
    ImmersedFronts<dim>::set_all_markers(const std::vector<Point<dim>> &x)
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
      force_cache.markers_moved();
    }



    template <int dim>
    typename ImmersedFronts<dim>::State
    ImmersedFronts<dim>::save() const
    {
      return State{cell_list, last_spread_forces};
    }



    template <int dim>
    void
    ImmersedFronts<dim>::restore(const State &saved)
    {
      cell_list          = saved.cells;
      last_spread_forces = saved.last_spread_forces;
      force_cache.markers_moved();
    }



    template <int dim>
    void
    ImmersedFronts<dim>::begin_step(const VectorType &velocity)
    {
      heun.begin(*coupling, front::all_markers(cell_list), velocity);
    }



    template <int dim>
    void
    ImmersedFronts<dim>::update_forces(
      const adhesion::CellAdhesion<dim> *adhesion)
    {
      if (force_cache.current(adhesion))
        return;
      front::membrane_forces(cell_list, segment_tensions, elastic_forces);
      force_cache.update(cell_list,
                         front::all_markers(cell_list),
                         elastic_forces,
                         adhesion,
                         bond_forces,
                         marker_forces);
    }



    template <int dim>
    void
    ImmersedFronts<dim>::forces_for_step(
      const double                       dt,
      const adhesion::CellAdhesion<dim> *adhesion)
    {
      AssertThrow(force_cache.at_markers(),
                  ExcMessage("update_forces() was not called for these "
                             "markers."));
      step_forces_markers = force_cache.markers();
      // Explicit: spread_forces() takes update_forces()'s own.
      if (parameters.membrane_force == CouplingParameters::explicit_force)
        return;
      const std::vector<Tensor<1, dim>> &velocity_n = heun.start_velocity();
      AssertDimension(velocity_n.size(), marker_forces.size());
      // Before the first step (and after a change of fronts) there is no
      // last force: dX = dt U^n.
      const bool have_last = last_spread_forces.size() == marker_forces.size();
      step_forces.resize(marker_forces.size());
      unsigned int first = 0;
      const auto   add =
        [&](const front::Front<dim>                    &f,
            const front::MembraneMechanics             &mechanics,
            const double                                viscosity,
            const std::vector<front::PointSpring<dim>> &springs) {
          const unsigned int n                   = f.n_markers();
          double             reference_perimeter = 0;
          for (unsigned int k = 0; k < n; ++k)
            reference_perimeter += f.reference_length(k);
          const double mobility
            = reference_perimeter / n
              / (parameters.mobility_constant * viscosity * finest_cell);
          const std::vector<double> dt_m(n, dt * mobility);
          const auto slice = [first, n](const std::vector<Tensor<1, dim>> &v) {
            return make_array_view(v.cbegin() + first, v.cbegin() + first + n);
          };
          const front::SegmentStiffness<dim> elastic(f, *mechanics.law);
          const std::vector<Tensor<1, dim>>  forces
            = front::linearized_forces<dim>(
              front::StiffnessWithSprings<dim, front::SegmentStiffness<dim>>{
                elastic,
                springs},
              slice(velocity_n),
              slice(marker_forces),
              have_last ? slice(last_spread_forces) :
                          ArrayView<const Tensor<1, dim>>(),
              dt,
              dt_m);
          std::copy(forces.begin(), forces.end(), step_forces.begin() + first);
          first += n;
        };
      for (unsigned int i = 0; i < cell_list.size(); ++i)
        {
          const auto &c = cell_list[i];
          add(c.membrane,
              c.membrane_mechanics,
              mean_viscosities.first,
              adhesion && parameters.semi_implicit_bonds ?
                adhesion->springs(cell_list, i) :
                std::vector<front::PointSpring<dim>>());
          if (c.nucleus)
            add(*c.nucleus, c.nucleus_mechanics, mean_viscosities.second, {});
        }
    }



    template <int dim>
    void
    ImmersedFronts<dim>::spread_forces(
      const AffineConstraints<double> &constraints,
      VectorType                      &rhs) const
    {
      Assert(step_forces_markers == static_cast<long>(force_cache.markers()),
             ExcMessage("forces_for_step() was not called for these "
                        "markers."));
      coupling->spread(parameters.membrane_force
                           == CouplingParameters::explicit_force ?
                         marker_forces :
                         step_forces,
                       constraints,
                       rhs);
    }



    template <int dim>
    void
    ImmersedFronts<dim>::move_markers(const VectorType &new_velocity,
                                      const double      dt)
    {
      set_all_markers(heun.move(*coupling, new_velocity, dt, "front marker"));
      if (parameters.membrane_force == CouplingParameters::semi_implicit_force)
        last_spread_forces = step_forces;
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
    }

    template <int dim>
    double
    ImmersedFronts<dim>::membrane_energy() const
    {
      double energy = 0.;
      front::for_each_front(cell_list,
                            [&energy](const front::Front<dim>        &f,
                                      const front::MembraneMechanics &m) {
                              energy += front::elastic_energy(f, *m.law);
                              if (m.bending_rigidity > 0)
                                energy
                                  += front::bending_energy(f,
                                                           m.bending_rigidity);
                            });
      return energy;
    }



    template class ImmersedFronts<2>;
  } // namespace coupling
} // namespace cellfront
