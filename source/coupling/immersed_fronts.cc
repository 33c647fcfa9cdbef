#include <cellfront/adhesion/cell_adhesion.h>
#include <cellfront/coupling/immersed_fronts.h>
#include <cellfront/front/bending.h>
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
    {}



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
      ++markers_version;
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
      ++markers_version;
    }



    template <int dim>
    void
    ImmersedFronts<dim>::begin_step(const VectorType &velocity)
    {
      markers_n = front::all_markers(cell_list);
      coupling->reinit(markers_n);
      coupling->interpolate(velocity, velocity_n);
    }



    template <int dim>
    void
    ImmersedFronts<dim>::update_forces(
      const adhesion::CellAdhesion<dim> *adhesion)
    {
      const long bonds = adhesion ? static_cast<long>(adhesion->version()) : 0;
      if (forces_markers == static_cast<long>(markers_version)
          && forces_bonds == bonds)
        return;
      front::membrane_forces(cell_list, segment_tensions, elastic_forces);
      // Work of the membrane forces from the previous state to this one
      // (zero after a retried step: it returns to that state).
      const std::vector<Point<dim>> x = front::all_markers(cell_list);
      if (work_markers.size() == x.size())
        for (unsigned int m = 0; m < x.size(); ++m)
          work += 0.5 * (work_forces[m] + elastic_forces[m])
                  * (x[m] - work_markers[m]);
      work_markers  = x;
      work_forces   = elastic_forces;
      marker_forces = elastic_forces;
      bond_forces.assign(marker_forces.size(), Tensor<1, dim>());
      if (adhesion)
        {
          adhesion->add_forces(cell_list, bond_forces);
          for (unsigned int m = 0; m < marker_forces.size(); ++m)
            marker_forces[m] += bond_forces[m];
        }
      forces_markers = markers_version;
      forces_bonds   = bonds;
    }



    template <int dim>
    void
    ImmersedFronts<dim>::forces_for_step(
      const double                       dt,
      const adhesion::CellAdhesion<dim> *adhesion)
    {
      AssertThrow(forces_markers == static_cast<long>(markers_version),
                  ExcMessage("update_forces() was not called for these "
                             "markers."));
      step_forces_markers = markers_version;
      // Explicit: spread_forces() takes update_forces()'s own.
      if (parameters.membrane_force == CouplingParameters::explicit_force)
        return;
      AssertDimension(velocity_n.size(), marker_forces.size());
      // Before the first step (and after a change of fronts) there is no
      // last force: dX = dt U^n.
      const bool have_last = last_spread_forces.size() == marker_forces.size();
      step_forces.resize(marker_forces.size());
      unsigned int first = 0;
      const auto   add
        = [&](const front::Front<dim>                    &f,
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
            // (diag(1 / (dt m_i)) + K) dX = U^n / m + F + F_bonds - F_last,
            // and F* = F - K dX.
            std::vector<Tensor<1, dim>> rhs(n);
            for (unsigned int i = 0; i < n; ++i)
              rhs[i] = velocity_n[first + i] * (dt / dt_m[i])
                       + (have_last ? marker_forces[first + i]
                                        - last_spread_forces[first + i] :
                                      Tensor<1, dim>());
            front::ImplicitSolveInfo          info;
            const std::vector<Tensor<1, dim>> correction
              = front::stiffness_times_implicit_displacement(f,
                                                             *mechanics.law,
                                                             springs,
                                                             rhs,
                                                             dt_m,
                                                             info);
            AssertThrow(info.converged,
                        ExcMessage("the semi-implicit membrane force did not "
                                   "converge in "
                                   + std::to_string(info.iterations)
                                   + " iterations."));
            for (unsigned int i = 0; i < n; ++i)
              step_forces[first + i] = marker_forces[first + i] - correction[i];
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
      Assert(step_forces_markers == static_cast<long>(markers_version),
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
      // Heun: predictor with u^n(X^n), corrector with u^{n+1}(X*).
      std::vector<Point<dim>> predicted(markers_n.size());
      for (unsigned int m = 0; m < markers_n.size(); ++m)
        predicted[m] = markers_n[m] + dt * velocity_n[m];
      coupling->reinit(predicted);
      std::vector<Tensor<1, dim>> velocity_new;
      coupling->interpolate(new_velocity, velocity_new);
      std::vector<Point<dim>> x(markers_n.size());
      for (unsigned int m = 0; m < markers_n.size(); ++m)
        {
          x[m] = markers_n[m] + 0.5 * dt * (velocity_n[m] + velocity_new[m]);
          for (unsigned int d = 0; d < dim; ++d)
            AssertThrow(std::isfinite(x[m][d]),
                        ExcMessage("a front marker position became "
                                   "non-finite."));
        }
      set_all_markers(x);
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
