#include <cellfront/core/simulation_control.h>
#include <cellfront/core/units.h>
#include <cellfront/coupling/front_set.h>
#include <cellfront/diagnostics/stress_probe.h>

#include <cmath>
#include <cstdio>
#include <iomanip>

namespace cellfront
{
  namespace coupling
  {
    using namespace dealii;

    namespace
    {
      /// The mean viscosity of the fluids on both sides of a cell membrane
      /// and of a nucleus (solver units), for the semi-implicit force.
      std::pair<double, double>
      mean_viscosities(const MembraneSetup<2> &setup)
      {
        const auto  &cells = *setup.population;
        const double mu0   = setup.reference_viscosity;
        return {0.5 * (1. + cells.cytoplasm_viscosity / mu0),
                0.5 * (cells.cytoplasm_viscosity + cells.nucleus_viscosity)
                  / mu0};
      }
    } // namespace



    FrontSet::FrontSet(const MembraneSetup<2> &setup)
      : ImmersedMembraneSet(
        setup,
        [&setup]() {
          return ImmersedFronts<2>(setup.population->create(*setup.units),
                                   *setup.coupling,
                                   *setup.velocity_dofs,
                                   setup.velocity_degree,
                                   setup.finest_cell,
                                   mean_viscosities(setup));
        },
        [&setup]() {
          return diagnostics::CellDiagnostics<2>(
            setup.directory,
            *setup.units,
            setup.velocity_dofs->get_communicator(),
            setup.resuming);
        })
    {
      start_membranes();
    }



    unsigned long long
    FrontSet::n_markers() const
    {
      return front::all_markers(cells()).size();
    }



    void
    FrontSet::bound_time_step(const double h, const TimeStepBound &bound) const
    {
      const SimulationControl &control = *setup.control;
      // The membrane force: dt <= c mu h / max dT/deps, with the mean
      // viscosity of the fluids on both sides (solver units: mu0 = 1), and
      // c from the stability measurements of the scheme in use.
      const double mu       = mean_viscosities(setup).first;
      const double stiffest = front::stiffest_segment(cells());
      const double c        = setup.coupling->membrane_force
                           == CouplingParameters::semi_implicit_force ?
                                control.semi_implicit_membrane_stability :
                                control.membrane_stability;
      if (stiffest > 0)
        bound(c * mu * h / stiffest, "membrane");
      // Bonds: dt <= c_b mu0 / k_max (mu0 = 1 in solver units).
      bound_by_bonds(1., bound);
    }



    double
    FrontSet::write_row(const double                                    time,
                        const std::vector<adhesion::MicrovilliSummary> &bonds)
    {
      diagnostics.write_time_series(time, cells(), fronts.tensions(), bonds);
      return diagnostics.last()[0].D;
    }



    void
    FrontSet::write_progress(std::ostream &line) const
    {
      line << std::setprecision(3) << "  D = " << diagnostics.last()[0].D
           << "  area change = " << std::setprecision(2)
           << diagnostics.last()[0].area_change;
    }



    void
    FrontSet::write_frame(const unsigned int   index,
                          const double         time,
                          const DoFHandler<2> &velocity_dofs,
                          const VectorType    &velocity,
                          const bool           last_good)
    {
      // After restore() (last good) the forces belong to other markers.
      update_forces();
      diagnostics::MarkerProfiles<2> profiles;
      if (bonds)
        profiles.adhesion_force = fronts.adhesion_forces();
      profiles.fluid_tangential_stress
        = diagnostics::fluid_tangential_stress(velocity_dofs,
                                               velocity,
                                               cells(),
                                               fronts.support_radius(),
                                               setup.solver_plasma_viscosity);
      diagnostics.write_fronts(index,
                               time,
                               cells(),
                               fronts.tensions(),
                               fronts.membrane_forces(),
                               profiles,
                               last_good);
    }



    void
    FrontSet::report_shapes(const double        time,
                            ConditionalOStream &out,
                            ConditionalOStream &) const
    {
      // What the cells did, in few digits (the tests compare this).
      const auto &m = diagnostics.last();
      char        line[256];
      for (unsigned int i = 0; i < m.size(); ++i)
        {
          std::snprintf(line,
                        sizeof(line),
                        "cell %u at t = %.3g [%s]: D = %.3f, theta/pi = %.3f, "
                        "area change = %.1e\n",
                        i,
                        time,
                        setup.units->time_unit().c_str(),
                        m[i].D,
                        m[i].theta / M_PI,
                        // Below 1e-9 a change is solver tolerance or
                        // round-off (the area correction): 0.
                        std::abs(m[i].area_change) < 1e-9 ? 0. :
                                                            m[i].area_change);
          out << line;
        }
    }



    std::string
    FrontSet::final_markers() const
    {
      double sx = 0., sy = 0.;
      for (const auto &x : front::all_markers(cells()))
        {
          sx += x[0];
          sy += x[1];
        }
      char line[256];
      std::snprintf(line,
                    sizeof(line),
                    "final markers: sum x = %.17g, sum y = %.17g\n",
                    sx,
                    sy);
      return line;
    }



    template <>
    void
    check_membrane_options<2>(const CouplingParameters &,
                              const adhesion::AdhesionParameters &adhesion,
                              const bool)
    {
      AssertThrow(adhesion.load_radius_um == 0.,
                  ExcMessage("adhesion/microvillus load radius is 3D only; in "
                             "2D it must be 0."));
      AssertThrow(adhesion.microvillus_density == 0.,
                  ExcMessage("adhesion/microvillus density is 3D only; in 2D "
                             "it must be 0 (give the number of microvilli and "
                             "the depth spacing)."));
    }



    template <>
    std::unique_ptr<MembraneSet<2>>
    create_membrane_set<2>(const MembraneSetup<2> &setup)
    {
      return std::make_unique<FrontSet>(setup);
    }
  } // namespace coupling
} // namespace cellfront
