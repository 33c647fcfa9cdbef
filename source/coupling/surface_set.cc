#include <cellfront/core/simulation_control.h>
#include <cellfront/core/units.h>
#include <cellfront/coupling/surface_set.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iomanip>
#include <sstream>

namespace cellfront
{
  namespace coupling
  {
    using namespace dealii;

    namespace
    {
      /// The viscosity that sets a membrane's response, for a cell membrane
      /// and a nucleus (solver units). The stability constants were
      /// measured with equal fluids (mu = mu0 = 1): a membrane in more
      /// viscous fluid than outside damps more and keeps the outside
      /// viscosity, a less viscous one takes the mean of the two, as in 2D.
      /// A cell's membrane has plasma outside, a nucleus cytoplasm.
      std::pair<double, double>
      membrane_viscosities(const MembraneSetup<3> &setup)
      {
        const auto  &population = *setup.population;
        const double mu0        = setup.reference_viscosity;
        const double mu1        = population.cytoplasm_viscosity / mu0;
        return {std::min(1., 0.5 * (1. + mu1)),
                std::min(mu1,
                         0.5 * (mu1 + population.nucleus_viscosity / mu0))};
      }
    } // namespace



    SurfaceSet::SurfaceSet(const MembraneSetup<3> &setup)
      : ImmersedMembraneSet(
        setup,
        [&setup]() {
          return ImmersedSurfaces(setup.population->create_surfaces(
                                    *setup.units),
                                  *setup.coupling,
                                  *setup.velocity_dofs,
                                  setup.velocity_degree,
                                  setup.finest_cell,
                                  membrane_viscosities(setup));
        },
        [&setup]() {
          return diagnostics::SurfaceDiagnostics(
            setup.directory,
            *setup.units,
            setup.velocity_dofs->get_communicator(),
            setup.adhesion->enabled(),
            setup.population->has_nucleus(),
            setup.resuming);
        })
    {
      start_membranes();
    }



    unsigned long long
    SurfaceSet::n_markers() const
    {
      return front::all_vertices(cells()).size();
    }



    void
    SurfaceSet::bound_time_step(const double         h,
                                const TimeStepBound &bound) const
    {
      const SimulationControl &control = *setup.control;
      // As in 2D, with the stiffest triangle's d tau / d lambda, and c from
      // the stability measurements of the membrane force in use.
      const auto [mu, mu_nucleus] = membrane_viscosities(setup);
      const double c              = setup.coupling->membrane_force
                           == CouplingParameters::semi_implicit_force ?
                                      control.semi_implicit_membrane_stability :
                                      control.membrane_stability;
      // Per membrane, in the order of for_each_surface() (each rank its
      // share of the triangles, reduced): the elastic bound and the
      // explicit bending bound dt <= c mu h l^2 / kappa, l the shortest edge
      // now (doc/detachment_3d.md, "Bending in 3D").
      const auto   membranes = fronts.membrane_bounds();
      unsigned int next      = 0;
      const auto   bound_membrane
        = [&](const front::ElasticSurface &s, const double mu_s) {
            const unsigned int i = next++;
            if (membranes.stiffest[i] > 0)
              bound(c * mu_s * h / membranes.stiffest[i], "membrane");
            if (s.bending && control.bending_stability > 0)
              {
                const double l = membranes.shortest_edge[i];
                bound(control.bending_stability * mu_s * h * l * l
                        / s.bending->rigidity(),
                      "bending");
              }
          };
      for (const auto &c : cells())
        {
          bound_membrane(c, mu);
          if (c.nucleus)
            bound_membrane(*c.nucleus, mu_nucleus);
        }
      // A bond is a point spring on the membrane: its force spreads over a
      // kernel of width ~h, so dt <= c_b mu h / k_max, the 2D bound with the
      // depth spacing replaced by h.
      bound_by_bonds(mu * h, bound);
    }



    double
    SurfaceSet::write_row(const double                                    time,
                          const std::vector<adhesion::MicrovilliSummary> &bonds)
    {
      diagnostics.write_time_series(time, cells(), bonds);
      return diagnostics.last()[0].D;
    }



    void
    SurfaceSet::detached(const std::vector<adhesion::MicrovilliSummary> &bonds)
    {
      bonds_at_detachment = bonds;
      deformation_at_detachment.clear();
      inclination_at_detachment.clear();
      for (const auto &m : diagnostics.last())
        {
          deformation_at_detachment.push_back(m.D);
          inclination_at_detachment.push_back(m.theta);
        }
    }



    void
    SurfaceSet::write_progress(std::ostream &line) const
    {
      line << std::setprecision(3) << "  D12 = " << diagnostics.last()[0].D
           << "  volume change = " << std::setprecision(2)
           << diagnostics.last()[0].volume_change;
    }



    void
    SurfaceSet::write_frame(const unsigned int index,
                            const double       time,
                            const DoFHandler<3> &,
                            const VectorType &,
                            const bool last_good)
    {
      update_forces();
      diagnostics.write_surfaces(index,
                                 time,
                                 cells(),
                                 fronts.forces(),
                                 fronts.adhesion_forces(),
                                 last_good);
    }



    void
    SurfaceSet::report_shapes(const double        time,
                              ConditionalOStream &out,
                              ConditionalOStream &verbose) const
    {
      const auto &m = diagnostics.last();
      char        line[256];
      for (unsigned int i = 0; i < m.size(); ++i)
        {
          std::snprintf(line,
                        sizeof(line),
                        "cell %u at t = %.3g [%s]: D12 = %.3f (shear-plane "
                        "profile %.3f), theta/pi = %.3f, volume change = "
                        "%.1e\n",
                        i,
                        time,
                        setup.units->time_unit().c_str(),
                        m[i].D,
                        m[i].profile_D,
                        m[i].theta / M_PI,
                        std::abs(m[i].volume_change) < 1e-9 ?
                          0. :
                          m[i].volume_change);
          out << line;
        }
      // The nucleus against its cell: its shape, its volume, and how far its
      // centroid moved from the cell's (over the cell's volume radius).
      const auto &n = diagnostics.last_nuclei();
      for (unsigned int i = 0; i < n.size(); ++i)
        {
          const double r      = std::cbrt(3. * m[i].volume / (4. * M_PI));
          const double offset = n[i].centroid.distance(m[i].centroid) / r;
          std::snprintf(line,
                        sizeof(line),
                        "nucleus of cell %u: D12 = %.3f, theta/pi = %.3f, "
                        "volume change = %.1e, centroid offset = %.1e R\n",
                        i,
                        n[i].D,
                        n[i].theta / M_PI,
                        std::abs(n[i].volume_change) < 1e-9 ?
                          0. :
                          n[i].volume_change,
                        // Below 1e-6 R an offset is solver tolerance
                        // (symmetric scenes have none): 0.
                        offset < 1e-6 ? 0. : offset);
          out << line;
        }
      verbose << "largest volume change of a cell in one step (before its "
                 "correction): "
              << fronts.largest_volume_drift() << std::endl;
    }



    void
    SurfaceSet::report_contact(ConditionalOStream &out) const
    {
      // The contact in 3D (lengths in the file's units).
      const Units &units = *setup.units;
      const double L     = units.length_scale;
      const char  *unit  = units.physical() ? "um" : "-";
      char         line[256];
      for (unsigned int i = 0; i < initial_bonds.size(); ++i)
        {
          const auto &b = initial_bonds[i];
          std::snprintf(line,
                        sizeof(line),
                        "cell %u at the start: contact area %.3g, footprint "
                        "of the bonded microvilli %.3g [%s^2], x in [%.3g, "
                        "%.3g], z in [%.3g, %.3g] [%s]\n",
                        i,
                        b.contact * L * L,
                        b.footprint * L * L,
                        unit,
                        b.trailing_edge * L,
                        b.leading_edge * L,
                        b.near_side * L,
                        b.far_side * L,
                        unit);
          out << line;
          if (!bonds_at_detachment.empty())
            {
              std::snprintf(line,
                            sizeof(line),
                            "cell %u at t_c: D12 = %.3f, theta/pi = %.3f, "
                            "contact area %.3g [%s^2]\n",
                            i,
                            deformation_at_detachment[i],
                            inclination_at_detachment[i] / M_PI,
                            bonds_at_detachment[i].contact * L * L,
                            unit);
              out << line;
            }
        }
    }



    std::string
    SurfaceSet::final_markers() const
    {
      Tensor<1, 3> sum;
      for (const auto &x : front::all_vertices(cells()))
        sum += x;
      char line[256];
      std::snprintf(line,
                    sizeof(line),
                    "final markers: sum x = %.17g, sum y = %.17g, sum z = "
                    "%.17g\n",
                    sum[0],
                    sum[1],
                    sum[2]);
      return line;
    }



    template <>
    void
    check_membrane_options<3>(const CouplingParameters &,
                              const adhesion::AdhesionParameters &adhesion,
                              const bool                          has_cells)
    {
      // Cells in 3D: triangulated membranes, with or without bonds and
      // cytoplasm of its own; what they do not have is refused here.
      if (!has_cells)
        return;
      std::ostringstream spacing;
      spacing << adhesion.depth_spacing_um;
      AssertThrow(adhesion.depth_spacing_um == 0.,
                  ExcMessage("adhesion/depth spacing = " + spacing.str()
                             + " with dimension = 3: a 3D microvillus is one "
                               "microvillus, there is no depth spacing; it "
                               "must be 0."));
    }



    template <>
    std::unique_ptr<MembraneSet<3>>
    create_membrane_set<3>(const MembraneSetup<3> &setup)
    {
      return std::make_unique<SurfaceSet>(setup);
    }
  } // namespace coupling
} // namespace cellfront
