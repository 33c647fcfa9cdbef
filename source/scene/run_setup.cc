// The setup of one run: mesh, flow, cells with their bonds, indicator and
// band, initial conditions, and the first output (or the checkpoint it goes
// on from).

#include <cellfront/adhesion/ligand_wall.h>
#include <cellfront/core/checkpoint.h>
#include <cellfront/core/output_files.h>

#include <deal.II/base/utilities.h>

#include "run.h"

namespace cellfront
{
  namespace scene
  {
    using namespace dealii;

    template <int dim>
    Scene<dim>::Run::Run(Scene &s, const unsigned int cycle)
      : scene(s)
      , cycle(cycle)
      , flow_series(output_files::flow_series(s.control.output_name,
                                              cycle,
                                              s.study.n_cycles))
      // No communicator: a communicator's TimerOutput sets a barrier at
      // every section's start and stop, which serializes the ranks' phases.
      // print_wall_time_statistics() reduces the per-rank times at the end.
      , timer(s.verbose_out,
              s.control.quiet() ? TimerOutput::never : TimerOutput::summary,
              TimerOutput::wall_times)
      , wall_clock(s.mpi_communicator, true)
      , triangulation(s.mpi_communicator,
                      Triangulation<dim>::limit_level_difference_at_vertices)
      , clock(s.control, s.units, s.study.refine == "time" ? cycle : 0)
      , fields(s.control.output_directory, flow_series, s.units)
      , detachment(s.control.stop_after_detachment / s.units.time_scale)
    {
      const Units &units = scene.units;
      const bool   space = scene.study.refine == "space";
      scene.mesh.create(triangulation,
                        units,
                        scene.boundary_conditions.periodic_directions(),
                        space ? cycle : 0);

      force  = std::make_unique<ScaledFunction<dim>>(scene.body_force,
                                                    units,
                                                    units.force_density_scale);
      solver = std::make_unique<flow::NavierStokesProjection<dim>>(
        triangulation,
        scene.flow_parameters,
        scene.boundary_conditions,
        scene.material,
        scene.flow_parameters.use_body_force ? force.get() : nullptr,
        timer);

      // The edge of the finest cells at the fronts (the kernel width follows
      // from it), and the band of them that follows the fronts.
      const double h_cell
        = scene.mesh.cell_size(scene.adaptation.front_band() ?
                                 scene.adaptation.maximum_level :
                                 scene.mesh.initial_global_refinement
                                   + (space ? cycle : 0),
                               units);
      const bool resuming = !scene.resume_folder.empty();
      if (!scene.cell_population.empty())
        {
          coupling::MembraneSetup<dim> setup;
          setup.population              = &scene.cell_population;
          setup.coupling                = &scene.coupling_parameters;
          setup.adhesion                = &scene.adhesion_parameters;
          setup.control                 = &scene.control;
          setup.units                   = &units;
          setup.velocity_dofs           = &solver->velocity_dof_handler();
          setup.velocity_degree         = scene.flow_parameters.velocity_degree;
          setup.finest_cell             = h_cell;
          kernel_cell                   = h_cell;
          setup.reference_viscosity     = scene.material.reference_viscosity();
          setup.solver_plasma_viscosity = scene.material.constant_viscosity();
          setup.channel_height          = scene.mesh.height(units);
          setup.directory               = scene.control.output_directory;
          setup.resuming                = resuming;
          membranes = coupling::create_membrane_set<dim>(setup);
          front_forces
            = [this](
                const AffineConstraints<double> &constraints,
                typename flow::NavierStokesProjection<dim>::VectorType &rhs) {
                membranes->spread_forces(constraints, rhs);
              };
          attach_indicator();
          if (scene.adaptation.front_band())
            {
              const double margin
                = scene.coupling_parameters.band_margin * h_cell;
              typename coupling::FrontBand<dim>::ContactZone contact;
              contact.levels = scene.adaptation.contact_levels;
              if (contact.levels > 0)
                {
                  contact.height
                    = scene.adaptation.contact_height / units.length_scale;
                  std::shared_ptr<const adhesion::LigandWall<dim>> wall
                    = adhesion::create_ligand_wall<dim>(
                      scene.adhesion_parameters.ligand_wall,
                      scene.mesh.height(units));
                  contact.wall_height = [wall](const Point<dim> &p) {
                    return wall->height(p);
                  };
                }
              band = std::make_unique<coupling::FrontBand<dim>>(
                membranes->support_radius() + margin,
                margin,
                scene.adaptation.minimum_level,
                scene.adaptation.maximum_level,
                std::move(contact),
                scene.adaptation.front_cell_weight);
              band->fit(triangulation, membranes->cells());
            }
        }
      solver->setup_dofs();

      ScaledFunction<dim> u0(scene.initial_velocity,
                             units,
                             units.velocity_scale);
      ScaledFunction<dim> p0(scene.initial_pressure, units, units.stress_scale);
      solver->set_initial_conditions(u0, p0, clock.time());
      growth = std::make_unique<diagnostics::GrowthCheck>(
        scene.growth_check,
        units,
        solver->velocity().linfty_norm());

      scene.verbose_out << "Cycle " << cycle << ": "
                        << triangulation.n_global_active_cells() << " cells, "
                        << solver->n_dofs() << " dofs, ";
      if (clock.automatic())
        scene.verbose_out << "automatic time step";
      else
        scene.verbose_out << clock.planned_steps()
                          << " steps of dt = " << clock.last_step() << " ["
                          << units.time_unit() << "]";
      scene.verbose_out << std::endl;

      if (resuming)
        {
          load_checkpoint(checkpoint::find(scene.resume_folder));
          return;
        }
      if (membranes)
        membranes->start(clock.time(), scene.pcout);
      if (scene.control.output_interval > 0)
        write_output();
    }



    template <int dim>
    void
    Scene<dim>::Run::attach_indicator()
    {
      // rho and mu see the cells through an indicator; with equal fluids
      // none is built or evaluated.
      const auto &cells = scene.cell_population;
      cell_fluids       = scene.material.set_cells(
        [this](const typename Triangulation<dim>::active_cell_iterator &c,
               const std::vector<Point<dim>>                           &points,
               std::vector<double> &cytoplasm,
               std::vector<double> &nucleus) {
          indicator->values(c, points, cytoplasm, nucleus);
        },
        cells.cytoplasm_density,
        cells.cytoplasm_viscosity,
        cells.has_nucleus() ? cells.nucleus_density : cells.cytoplasm_density,
        cells.has_nucleus() ? cells.nucleus_viscosity :
                                    cells.cytoplasm_viscosity);
      if (scene.material.constant())
        return;
      coupling::IndicatorSetup<dim> setup;
      setup.triangulation   = &triangulation;
      setup.support_radius  = membranes->support_radius();
      setup.smoothing_width = scene.coupling_parameters.indicator_width_factor
                              * setup.support_radius;
      setup.kernel            = membranes->kernel();
      setup.kernel_width      = membranes->kernel_width();
      setup.quadrature_points = scene.coupling_parameters.quadrature_points;
      setup.periodic_directions
        = scene.boundary_conditions.periodic_directions();
      indicator
        = coupling::create_indicator<dim>(scene.coupling_parameters.indicator,
                                          setup);
    }



    // Here, where the members' classes are complete; cell_fluids detaches
    // the cells from the material model before the indicator goes.
    template <int dim>
    Scene<dim>::Run::~Run()
    {}

    template Scene<2>::Run::Run(Scene<2> &, const unsigned int);
    template Scene<3>::Run::Run(Scene<3> &, const unsigned int);
    template Scene<2>::Run::~Run();
    template Scene<3>::Run::~Run();
  } // namespace scene
} // namespace cellfront
