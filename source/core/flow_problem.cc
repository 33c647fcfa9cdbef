#include <cellfront/core/error_message.h>
#include <cellfront/core/flow_problem.h>
#include <cellfront/core/scaled_function.h>
#include <cellfront/diagnostics/cell_diagnostics.h>
#include <cellfront/flow/navier_stokes_projection.h>

#include <deal.II/base/quadrature_lib.h>
#include <deal.II/base/timer.h>
#include <deal.II/base/utilities.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/numerics/data_out.h>
#include <deal.II/numerics/vector_tools.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <sstream>

namespace cellfront
{
  using namespace dealii;

  template <int dim>
  FlowProblem<dim>::FlowProblem(const MPI_Comm mpi_communicator)
    : mpi_communicator(mpi_communicator)
    , pcout(std::cout, Utilities::MPI::this_mpi_process(mpi_communicator) == 0)
    , verbose_out(std::cout,
                  Utilities::MPI::this_mpi_process(mpi_communicator) == 0)
    , initial_velocity("/initial conditions/velocity", dim)
    , initial_pressure("/initial conditions/pressure", 1)
    , body_force("/body force", dim)
    , exact_velocity("/exact solution/velocity", dim)
    , exact_pressure("/exact solution/pressure", 1)
  {
    set_zero_default(initial_velocity, dim);
    set_zero_default(body_force, dim);
    set_zero_default(exact_velocity, dim);
  }



  template <int dim>
  void
  FlowProblem<dim>::setup_units()
  {
    units.set_reference_viscosity(material.reference_viscosity());
    material.initialize(units);
    boundary_conditions.initialize(units, mesh.height(units));
    // Checks across sections, before any work.
    if (adhesion_parameters.enabled())
      {
        AssertThrow(units.physical(),
                    ExcMessage("adhesion/ligand wall = "
                               + adhesion_parameters.ligand_wall
                               + " needs units/system = physical (the bond "
                                 "kinetics have rates in 1/s)."));
        AssertThrow(!cell_population.empty(),
                    ExcMessage("adhesion/ligand wall = "
                               + adhesion_parameters.ligand_wall
                               + " needs cells (cells/shape is none)."));
      }
    verbose_out.set_condition(
      !control.quiet()
      && Utilities::MPI::this_mpi_process(mpi_communicator) == 0);
  }



  template <int dim>
  bool
  FlowProblem<dim>::run()
  {
    if (units.physical())
      verbose_out << "Physical units: R = " << units.length_scale
                  << " um, 1/k = " << units.time_scale * 1e3
                  << " ms, kR = " << units.velocity_scale
                  << " um/s, mu0 k = " << units.stress_scale << " Pa, Re = "
                  << units.reynolds_number(material.constant_density()
                                           * units.density_scale)
                  << std::endl;

    for (unsigned int cycle = 0; cycle < study.n_cycles; ++cycle)
      run_cycle(cycle);

    bool passed = true;
    if (study.errors_wanted())
      {
        std::ostringstream table;
        passed = study.report(table);
        pcout << table.str();
        if (!control.quiet())
          {
            verbose_out << "\ndeal.II convergence tables (solver units):\n";
            if (Utilities::MPI::this_mpi_process(mpi_communicator) == 0)
              {
                study.velocity_table.output_table(std::cout);
                study.pressure_table.output_table(std::cout);
              }
          }
      }
    return passed;
  }



  template <int dim>
  bool
  FlowProblem<dim>::run_cycle(const unsigned int cycle)
  {
    TimerOutput timer(mpi_communicator,
                      verbose_out,
                      control.quiet() ? TimerOutput::never :
                                        TimerOutput::summary,
                      TimerOutput::wall_times);
    Timer       wall_clock(mpi_communicator, true);

    parallel::distributed::Triangulation<dim> triangulation(
      mpi_communicator,
      Triangulation<dim>::limit_level_difference_at_vertices);
    const bool space = study.refine == "space";
    mesh.create(triangulation,
                units,
                boundary_conditions.periodic_in_x(),
                space ? cycle : 0);

    ScaledFunction<dim> force(body_force, units, units.force_density_scale);
    flow::NavierStokesProjection<dim> solver(triangulation,
                                             flow_parameters,
                                             boundary_conditions,
                                             material,
                                             flow_parameters.use_body_force ?
                                               &force :
                                               nullptr,
                                             timer);

    // The cells: fronts, their coupling, their fluids, their band.
    std::unique_ptr<coupling::ImmersedCells<dim>> cells;
    if (!cell_population.empty())
      {
        cells = std::make_unique<coupling::ImmersedCells<dim>>(
          cell_population.create(units),
          coupling_parameters);
        const unsigned int finest_level
          = adaptation.front_band() ?
              adaptation.maximum_level :
              mesh.initial_global_refinement + (space ? cycle : 0);
        cells->attach(solver.velocity_dof_handler(),
                      flow_parameters.velocity_degree,
                      mesh.cell_size(finest_level, units),
                      boundary_conditions.periodic_in_x());
        if (adhesion_parameters.enabled())
          cells->enable_adhesion(adhesion_parameters, units);
        material.set_cells(
          [&cells](
            const typename Triangulation<dim>::active_cell_iterator &cell,
            const std::vector<Point<dim>>                           &points,
            std::vector<double>                                     &cytoplasm,
            std::vector<double>                                     &nucleus) {
            cells->indicators(cell, points, cytoplasm, nucleus);
          },
          cell_population.cytoplasm_density,
          cell_population.cytoplasm_viscosity,
          cell_population.has_nucleus() ? cell_population.nucleus_density :
                                          cell_population.cytoplasm_density,
          cell_population.has_nucleus() ? cell_population.nucleus_viscosity :
                                          cell_population.cytoplasm_viscosity);
        solver.set_force_callback(
          [&cells](
            const AffineConstraints<double>                        &constraints,
            typename flow::NavierStokesProjection<dim>::VectorType &rhs) {
            cells->spread_forces(constraints, rhs);
          });
        if (adaptation.front_band())
          refine_front_band(triangulation, *cells, nullptr);
      }
    solver.setup_dofs();

    // Constant time step that ends exactly at the end time.
    const double t0 = control.start_time / units.time_scale;
    const double t1 = control.end_time / units.time_scale;
    double       dt = control.time_step / units.time_scale;
    if (!space)
      dt /= std::pow(2., cycle);
    const unsigned int n_steps
      = t1 > t0 ? static_cast<unsigned int>(std::ceil((t1 - t0) / dt - 1e-8)) :
                  0;
    if (n_steps > 0)
      dt = (t1 - t0) / n_steps;

    ScaledFunction<dim> u0(initial_velocity, units, units.velocity_scale);
    ScaledFunction<dim> p0(initial_pressure, units, units.stress_scale);
    solver.set_initial_conditions(u0, p0, t0);

    verbose_out << "Cycle " << cycle << ": "
                << triangulation.n_global_active_cells() << " cells, "
                << solver.n_dofs() << " dofs, " << n_steps
                << " steps of dt = " << dt << " [" << units.time_unit() << "]"
                << std::endl;

    const std::string name
      = control.output_name
        + (study.n_cycles > 1 ? "-cycle" + Utilities::int_to_string(cycle, 2) :
                                std::string());
    pvd_records.clear();
    unsigned int output_index = 0;
    if (control.output_interval > 0)
      write_output(solver, name, output_index++);

    std::unique_ptr<diagnostics::CellDiagnostics<dim>> cell_diagnostics;
    if (cells)
      {
        cell_diagnostics = std::make_unique<diagnostics::CellDiagnostics<dim>>(
          control.output_directory,
          units,
          Utilities::MPI::this_mpi_process(mpi_communicator) == 0);
        const auto a = cells->adhesion_summaries();
        cell_diagnostics->write_time_series(solver.time(), cells->cells(), a);
        for (unsigned int i = 0; i < a.size(); ++i)
          pcout << "cell " << i << ": " << a[i].bonded
                << " bonded microvilli at the start, "
                << std::lround(a[i].bonds) << " bonds" << std::endl;
        if (control.output_interval > 0)
          cell_diagnostics->write_fronts(0,
                                         solver.time(),
                                         cells->cells(),
                                         profiles(*cells, solver));
      }
    // D of the first cell over the run, for the end-of-run report.
    std::vector<std::pair<double, double>> deformation_history;
    // Detachment: the time the last bond of the last attached cell broke,
    // forgotten if a bond forms again.
    double detachment_time = -1.;

    bool         steady   = false;
    bool         detached = false; // and for long enough to stop
    unsigned int step     = 0;
    for (; step < n_steps && !steady && !detached; ++step)
      {
        try
          {
            if (cells)
              {
                TimerOutput::Scope scope(timer, "fronts");
                cells->prepare_step(solver.velocity());
                if (!material.constant())
                  cells->update_indicators();
              }
            solver.advance(dt);
            if (cells)
              {
                TimerOutput::Scope scope(timer, "fronts");
                cells->finish_step(solver.velocity(), dt);
              }
          }
        catch (const std::exception &e)
          {
            // Keep the last good state for inspection, then stop.
            write_output(solver, name + "-last-good", 0, false);
            throw std::runtime_error(
              std::string("the run stopped at step ") + std::to_string(step + 1)
              + " (t = " + std::to_string(solver.time() * units.time_scale)
              + "): " + error_message(e)
              + "\nThe last good state was written to "
              + control.output_directory + "/" + name + "-last-good.");
          }

        const unsigned int done = step + 1;
        if (cells)
          {
            const auto adhesion = cells->adhesion_summaries();
            cell_diagnostics->write_time_series(solver.time(),
                                                cells->cells(),
                                                adhesion);
            deformation_history.emplace_back(solver.time(),
                                             cell_diagnostics->last()[0].D);
            if (!adhesion.empty())
              {
                const bool bonded = std::any_of(adhesion.begin(),
                                                adhesion.end(),
                                                [](const auto &a) {
                                                  return a.bonded > 0;
                                                });
                if (bonded)
                  detachment_time = -1.;
                else if (detachment_time < 0)
                  detachment_time = solver.time();
                detached
                  = detachment_time >= 0 && control.stop_after_detachment > 0
                    && solver.time() - detachment_time
                         >= control.stop_after_detachment / units.time_scale;
              }
          }
        if (control.steady_state_tolerance > 0
            && solver.relative_change() < control.steady_state_tolerance)
          steady = true;

        if (control.progress_interval > 0
            && (done % control.progress_interval == 0 || done == n_steps))
          {
            const double       elapsed = wall_clock.wall_time();
            const double       left    = elapsed / done * (n_steps - done);
            std::ostringstream line;
            line << "step " << std::setw(6) << done
                 << "  t = " << std::scientific << std::setprecision(4)
                 << solver.time() << " [" << units.time_unit() << "]";
            if (units.physical())
              line << " (" << solver.time() * units.time_scale * 1e3 << " ms)";
            if (cells)
              line << std::setprecision(3)
                   << "  D = " << cell_diagnostics->last()[0].D
                   << "  area change = " << std::setprecision(2)
                   << cell_diagnostics->last()[0].area_change;
            line << std::setprecision(2) << "  dt = " << dt
                 << "  CFL = " << solver.cfl_number()
                 << "  du/dt = " << solver.relative_change()
                 << "  iterations u/p = " << solver.velocity_iterations() << "/"
                 << solver.pressure_iterations()
                 << "  dofs = " << solver.n_dofs() << std::fixed
                 << std::setprecision(1) << "  wall = " << elapsed
                 << " s  left ~ " << left << " s";
            verbose_out << line.str() << std::endl;
          }

        if (control.output_interval > 0
            && (done % control.output_interval == 0 || done == n_steps || steady
                || detached))
          {
            if (cells)
              cell_diagnostics->write_fronts(output_index,
                                             solver.time(),
                                             cells->cells(),
                                             profiles(*cells, solver));
            write_output(solver, name, output_index++);
          }

        if (cells && adaptation.front_band() && done < n_steps
            && cells->needs_remesh())
          {
            TimerOutput::Scope scope(timer, "adapt mesh");
            refine_front_band(triangulation, *cells, &solver);
          }

        if (adaptation.due(done) && done < n_steps && !steady && !detached)
          {
            TimerOutput::Scope scope(timer, "adapt mesh");
            Vector<float>      indicators;
            solver.estimate_error(indicators);
            adaptation.mark_cells(triangulation, indicators);
            triangulation.prepare_coarsening_and_refinement();
            solver.prepare_for_mesh_change();
            triangulation.execute_coarsening_and_refinement();
            solver.finish_mesh_change();
            if (cells)
              cells->mesh_changed();
          }
      }

    if (cells)
      {
        // What the cells did, in few digits (the tests compare this).
        const auto &m = cell_diagnostics->last();
        char        line[256];
        for (unsigned int i = 0; i < m.size(); ++i)
          {
            std::snprintf(line,
                          sizeof(line),
                          "cell %u at t = %.3g [%s]: D = %.3f, theta/pi = "
                          "%.3f, area change = %.1e\n",
                          i,
                          solver.time(),
                          units.time_unit().c_str(),
                          m[i].D,
                          m[i].theta / M_PI,
                          // Round-off (the area correction) prints as 0.
                          std::abs(m[i].area_change) < 1e-12 ?
                            0. :
                            m[i].area_change);
            pcout << line;
          }
        if (!deformation_history.empty())
          {
            pcout << "cell 0 D at 1/4, 1/2, 3/4 and all of the run:";
            for (const double f : {0.25, 0.5, 0.75, 1.})
              {
                const unsigned int k = std::min<unsigned int>(
                  deformation_history.size() - 1,
                  static_cast<unsigned int>(
                    std::lround(f * deformation_history.size()))
                    - 1);
                std::snprintf(line,
                              sizeof(line),
                              " %.3f",
                              deformation_history[k].second);
                pcout << line;
              }
            pcout << std::endl;
          }
        if (cells->adhesive())
          {
            const auto a = cells->adhesion_summaries();
            for (unsigned int i = 0; i < a.size(); ++i)
              {
                std::snprintf(line,
                              sizeof(line),
                              "cell %u: %u bonded microvilli at the end; %u "
                              "clusters formed after the start, %u broken, "
                              "%u of them rearmost; first rupture at the "
                              "trailing edge: %s\n",
                              i,
                              a[i].bonded,
                              a[i].formed,
                              a[i].ruptures,
                              a[i].trailing_ruptures,
                              a[i].ruptures == 0          ? "none" :
                              a[i].first_rupture_trailing ? "yes" :
                                                            "no");
                pcout << line;
              }
            if (detachment_time >= 0)
              {
                std::snprintf(line,
                              sizeof(line),
                              "detached: contact time t_c = %.3g [%s]",
                              detachment_time,
                              units.time_unit().c_str());
                pcout << line;
                if (units.physical())
                  {
                    std::snprintf(line,
                                  sizeof(line),
                                  " = %.3g ms",
                                  detachment_time * units.time_scale * 1e3);
                    pcout << line;
                  }
                pcout << std::endl;
              }
            else
              pcout << "not detached at the end" << std::endl;
          }
        material.set_cells({}, 0, 0, 0, 0);
      }
    if (control.steady_state_tolerance > 0)
      pcout << "Cycle " << cycle << ": steady state "
            << (steady ? "reached" : "NOT reached") << std::endl;
    verbose_out << "Cycle " << cycle << ": " << step << " steps, "
                << solver.n_dofs() << " dofs, "
                << solver.momentum_matrix_assemblies()
                << " momentum matrix assemblies, "
                << solver.preconditioner_builds() << " AMG builds ("
                << solver.preconditioner_retries()
                << " after a failed solve), wall time "
                << wall_clock.wall_time() << " s" << std::endl;

    if (study.errors_wanted())
      {
        ScaledFunction<dim> u_exact(exact_velocity,
                                    units,
                                    units.velocity_scale);
        ScaledFunction<dim> p_exact(exact_pressure, units, units.stress_scale);
        u_exact.set_time(solver.time());
        p_exact.set_time(solver.time());
        if (boundary_conditions.pressure_has_null_space())
          solver.match_pressure_mean(p_exact);

        const auto l2_error = [&](const DoFHandler<dim> &dofs,
                                  const auto            &vector,
                                  const Function<dim>   &exact) {
          Vector<float> cellwise(triangulation.n_active_cells());
          VectorTools::integrate_difference(dofs,
                                            vector,
                                            exact,
                                            cellwise,
                                            QGauss<dim>(dofs.get_fe().degree
                                                        + 2),
                                            VectorTools::L2_norm);
          return VectorTools::compute_global_error(triangulation,
                                                   cellwise,
                                                   VectorTools::L2_norm);
        };
        ConvergenceStudy::Row row;
        row.cells     = triangulation.n_global_active_cells();
        row.dofs      = solver.n_dofs();
        row.time_step = dt;
        row.velocity_error
          = l2_error(solver.velocity_dof_handler(), solver.velocity(), u_exact);
        row.pressure_error
          = l2_error(solver.pressure_dof_handler(), solver.pressure(), p_exact);
        study.add(row);
        study.velocity_table.error_from_exact(solver.velocity_dof_handler(),
                                              solver.velocity(),
                                              u_exact);
        study.pressure_table.error_from_exact(solver.pressure_dof_handler(),
                                              solver.pressure(),
                                              p_exact);
      }
    return steady;
  }



  template <int dim>
  void
  FlowProblem<dim>::refine_front_band(
    parallel::distributed::Triangulation<dim> &triangulation,
    coupling::ImmersedCells<dim>              &cells,
    flow::NavierStokesProjection<dim>         *solver)
  {
    for (unsigned int pass = 0; pass <= adaptation.maximum_level; ++pass)
      {
        if (!cells.mark_band(triangulation,
                             adaptation.minimum_level,
                             adaptation.maximum_level))
          break;
        triangulation.prepare_coarsening_and_refinement();
        if (solver)
          solver->prepare_for_mesh_change();
        triangulation.execute_coarsening_and_refinement();
        if (solver)
          solver->finish_mesh_change();
      }
    cells.band_rebuilt();
    cells.mesh_changed();
  }



  template <int dim>
  diagnostics::MarkerProfiles<dim>
  FlowProblem<dim>::profiles(
    const coupling::ImmersedCells<dim>      &cells,
    const flow::NavierStokesProjection<dim> &solver) const
  {
    diagnostics::MarkerProfiles<dim> p;
    if (cells.adhesive())
      p.adhesion_force = cells.adhesion_forces();
    p.fluid_tangential_stress
      = cells.fluid_tangential_stress(solver.velocity(),
                                      material.constant_viscosity());
    return p;
  }



  template <int dim>
  void
  FlowProblem<dim>::write_output(
    const flow::NavierStokesProjection<dim> &solver,
    const std::string                       &name,
    const unsigned int                       index,
    const bool                               time_series)
  {
    // Fields in the file's units: um/s and Pa in physical mode.
    using VectorType = typename flow::NavierStokesProjection<dim>::VectorType;
    VectorType u(solver.velocity()), p(solver.pressure());
    {
      VectorType u_owned(solver.velocity().locally_owned_elements(),
                         mpi_communicator);
      u_owned = solver.velocity();
      u_owned *= units.velocity_scale;
      u = u_owned;
      VectorType p_owned(solver.pressure().locally_owned_elements(),
                         mpi_communicator);
      p_owned = solver.pressure();
      p_owned *= units.stress_scale;
      p = p_owned;
    }
    const std::string u_name
      = units.physical() ? "velocity_um_per_s" : "velocity";
    const std::string p_name = units.physical() ? "pressure_Pa" : "pressure";

    DataOut<dim> data_out;
    data_out.add_data_vector(
      solver.velocity_dof_handler(),
      u,
      std::vector<std::string>(dim, u_name),
      std::vector<DataComponentInterpretation::DataComponentInterpretation>(
        dim,
        DataComponentInterpretation::component_is_part_of_vector));
    data_out.add_data_vector(solver.pressure_dof_handler(), p, p_name);
    Vector<float> subdomain(
      solver.velocity_dof_handler().get_triangulation().n_active_cells());
    subdomain = static_cast<float>(solver.velocity_dof_handler()
                                     .get_triangulation()
                                     .locally_owned_subdomain());
    data_out.add_data_vector(solver.velocity_dof_handler(),
                             subdomain,
                             "subdomain");
    data_out.build_patches(solver.velocity_dof_handler().get_fe().degree);

    const std::string directory = control.output_directory + "/";
    if (Utilities::MPI::this_mpi_process(mpi_communicator) == 0)
      std::filesystem::create_directories(directory);
    MPI_Barrier(mpi_communicator);
    const std::string pvtu
      = data_out.write_vtu_with_pvtu_record(directory,
                                            name,
                                            index,
                                            mpi_communicator,
                                            5);
    // Time in ms in physical mode, else in solver units.
    const double t = units.physical() ? solver.time() * units.time_scale * 1e3 :
                                        solver.time();
    if (!time_series)
      return;
    pvd_records.emplace_back(t, pvtu);
    if (Utilities::MPI::this_mpi_process(mpi_communicator) == 0)
      {
        std::ofstream pvd(directory + name + ".pvd");
        DataOutBase::write_pvd_record(pvd, pvd_records);
      }
  }

  template class FlowProblem<2>;
} // namespace cellfront
