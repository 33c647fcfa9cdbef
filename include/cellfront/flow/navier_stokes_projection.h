#pragma once

#include <cellfront/flow/flow_dofs.h>
#include <cellfront/flow/force_term.h>
#include <cellfront/flow/history_transfer.h>
#include <cellfront/flow/matrix_free_rhs.h>
#include <cellfront/flow/momentum_assembler.h>
#include <cellfront/flow/momentum_matrix.h>
#include <cellfront/flow/momentum_solver.h>
#include <cellfront/flow/owned_values.h>
#include <cellfront/flow/pressure_projection.h>
#include <cellfront/flow/time_history.h>

#include <deal.II/base/function.h>
#include <deal.II/base/timer.h>

#include <deal.II/lac/trilinos_vector.h>
#include <deal.II/lac/vector.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_handler.h>

#include <boost/signals2/connection.hpp>

namespace cellfront
{
  namespace flow
  {
    class FlowParameters;
    template <int dim>
    class BoundaryConditions;
    template <int dim>
    class MaterialModel;

    /**
     * Incompressible Navier-Stokes with variable density and viscosity,
     *   rho (u_t + u.grad u) = div(mu (grad u + grad u^T)) - grad p + f,
     *   div u = 0,
     * in solver units, by the pressure-correction projection scheme of
     * Guermond and Salgado (J. Comput. Phys. 228, 2009): BDF2 in time (BDF1
     * for the first step), one elliptic momentum solve with the extrapolated
     * pressure p# = p^n + 4/3 phi^n - 1/3 phi^{n-1}, then a pressure Poisson
     * equation with the constant coefficient chi = min rho,
     *   (grad phi, grad q) = -(3 chi / (2 dt)) (div u^{n+1}, q),
     * and p^{n+1} = p^n + phi^{n+1} (optionally minus the projection of
     * mu div u^{n+1}). The pressure matrix is thus constant on a mesh; the
     * momentum matrix is reassembled only when rho, mu, dt or an implicit
     * convection field change. Taylor-Hood Q_k/Q_{k-1} on a distributed,
     * adaptively refined mesh; Trilinos AMG-preconditioned Krylov solvers.
     *
     * The time step may change from one step to the next: advance() then
     * uses the variable-step BDF2 formula, extrapolations and pressure
     * predictor (see TimeHistory::coefficients()), which reduce to the ones
     * above for a constant step. save_state() and restore_state() let a
     * caller redo a step, e.g. with half the step after a failed solve.
     *
     * This class wires the parts and tells the step: the spaces and
     * constraints (FlowDoFs), the solution levels (TimeHistory), the
     * momentum assembly (MomentumAssembler over the terms, into a
     * MomentumMatrix), its solve (MomentumSolver), the projection
     * (PressureProjection) and the transfer of the history across mesh
     * changes and checkpoints (HistoryTransfer).
     */
    template <int dim>
    class NavierStokesProjection
    {
    public:
      using VectorType = dealii::TrilinosWrappers::MPI::Vector;

      NavierStokesProjection(
        dealii::parallel::distributed::Triangulation<dim> &triangulation,
        const FlowParameters                              &parameters,
        const BoundaryConditions<dim>                     &boundary_conditions,
        const MaterialModel<dim>                          &material,
        dealii::Function<dim>                             *body_force,
        dealii::TimerOutput                               &timer);

      ~NavierStokesProjection();

      /// Extra forces on the momentum equation (the fronts'), given to
      /// advance(): called during each momentum assembly of the step to add
      /// to the right-hand side.
      using FrontForces = typename ForceTerm<dim>::FrontForces;

      /// Edge length of the smallest cells.
      double
      minimal_cell_size() const
      {
        return dofs.h_min;
      }

      /// Distribute dofs and size everything for the current mesh.
      void
      setup_dofs();

      /// Interpolate initial velocity and pressure (solver units).
      void
      set_initial_conditions(dealii::Function<dim> &velocity,
                             dealii::Function<dim> &pressure,
                             const double           time);

      /// Advance by one time step of length dt, which may differ from the
      /// previous one (variable-step BDF2). Throws if a linear solver fails
      /// or the new velocity is not finite; the state is then still the last
      /// good one. `front_forces` (if not empty) adds the immersed fronts'
      /// forces to every momentum right-hand side of the step.
      void
      advance(const double dt, const FrontForces &front_forces = {});

      /// Everything advance() needs to (re)do a step from the current time:
      /// the solution history, the time, the step counter and the step
      /// lengths of the history. Valid only on the mesh and dofs it was taken
      /// on; treat it as opaque.
      struct State
      {
        TimeHistory history;
        /// Mesh and dof layout the vectors belong to.
        unsigned int                    mesh_version = 0;
        dealii::types::global_dof_index n_dofs       = 0;
      };

      /// A copy of the current state.
      State
      save_state() const;

      /// Return to a state saved by save_state() on the same mesh (no
      /// refinement and no setup_dofs() since; throws otherwise). The next
      /// advance(dt) continues from it with the variable-step coefficients
      /// for dt and the saved previous step, and reassembles the momentum
      /// matrix and its preconditioner so that the result does not depend on
      /// the discarded steps.
      void
      restore_state(const State &state);

      /// Checkpoints. Before Triangulation::save(): attach the solution
      /// history (both velocity levels, the pressure and both increments) to
      /// the mesh, to be written with it.
      void
      prepare_for_serialization();
      /// After Triangulation::load() of a mesh saved so, and after reading
      /// the scalars (serialize_scalars()): distribute the dofs and read the
      /// solution history back, value for value. The momentum operator and
      /// its AMG are built afresh at the next step.
      void
      deserialize();
      /// Read or write the time, the step count, the previous step and the
      /// increments' step scales (cellfront/core/archive.h).
      template <class Archive>
      void
      serialize_scalars(Archive &ar)
      {
        history.serialize_scalars(ar);
      }
      /// Build the momentum matrix and its AMG afresh at the next step, as a
      /// run resumed from a checkpoint does: called at every checkpoint, it
      /// makes the steps after it independent of when the AMG was built
      /// before, so that a resumed run repeats the uninterrupted one.
      void
      reset_operators()
      {
        momentum_matrix.valid = false;
      }

      /// Length of the last step taken (0 before the first step).
      double
      previous_time_step() const
      {
        return history.previous_dt;
      }

      /// Kelly indicator of the velocity, per locally owned cell.
      void
      estimate_error(dealii::Vector<float> &indicators) const;

      /// Around Triangulation::execute_coarsening_and_refinement(): store
      /// the solution history, then restore it on the new mesh.
      void
      prepare_for_mesh_change();
      void
      finish_mesh_change();

      /// Shift the pressure by a constant so that its mean equals that of
      /// `reference` (used where the pressure has a null space).
      void
      match_pressure_mean(dealii::Function<dim> &reference);

      double
      time() const
      {
        return history.time;
      }
      unsigned int
      step_number() const
      {
        return history.step_number;
      }
      const dealii::DoFHandler<dim> &
      velocity_dof_handler() const
      {
        return dofs.velocity;
      }
      const dealii::DoFHandler<dim> &
      pressure_dof_handler() const
      {
        return dofs.pressure;
      }
      const VectorType &
      velocity() const
      {
        return history.velocity_n;
      }
      const VectorType &
      pressure() const
      {
        return history.pressure_n;
      }
      dealii::types::global_dof_index
      n_dofs() const
      {
        return dofs.n_dofs();
      }

      /// ||u^{n+1} - u^n|| / (dt ||u^{n+1}||) of the last step (dof l2).
      double
      relative_change() const
      {
        return last_relative_change;
      }
      /// max |u| dt / h_min of the last step (nodal values).
      double
      cfl_number() const
      {
        return last_cfl;
      }
      /// The largest |u_i| the velocity boundary conditions impose at the
      /// current time (all ranks).
      double
      largest_boundary_velocity() const;
      unsigned int
      velocity_iterations() const
      {
        return momentum_solver.iterations();
      }
      unsigned int
      pressure_iterations() const
      {
        return pressure_projection.iterations();
      }
      /// How many times the momentum matrix and its AMG were (re)built.
      unsigned int
      momentum_matrix_assemblies() const
      {
        return n_momentum_assemblies;
      }

      /// Cells whose momentum matrix the last assembly corrected for the
      /// cells' fluids (0 when the matrix was assembled in full).
      unsigned int
      corrected_cells() const
      {
        return momentum_assembler.corrected_cells();
      }
      /// The same, on this rank only (the load balance of parallel runs).
      unsigned int
      locally_corrected_cells() const
      {
        return momentum_assembler.locally_corrected_cells();
      }
      /// How many times the background momentum matrix was assembled.
      unsigned int
      background_assemblies() const
      {
        return momentum_assembler.background_assemblies();
      }

      unsigned int
      preconditioner_builds() const
      {
        return momentum_solver.preconditioner_builds();
      }
      /// Momentum solves that failed with a reused preconditioner and were
      /// redone with a new one.
      unsigned int
      preconditioner_retries() const
      {
        return momentum_solver.preconditioner_retries();
      }

    private:
      const FlowParameters     &parameters;
      const MaterialModel<dim> &material;
      dealii::Function<dim>    *body_force;
      dealii::TimerOutput      &timer;

      FlowDoFs<dim>           dofs;
      TimeHistory             history;
      HistoryTransfer<dim>    history_transfer;
      MomentumMatrix<dim>     momentum_matrix;
      MomentumAssembler<dim>  momentum_assembler;
      MomentumSolver<dim>     momentum_solver;
      PressureProjection<dim> pressure_projection;
      /// The right-hand sides on the matrix-free path.
      MatrixFreeRhs<dim> matrix_free_rhs;
      VectorType         momentum_rhs;
      /// The new velocity into the history's ghosted layout.
      CachedImport velocity_import;

      /// Counts setup_dofs() calls and mesh changes, to refuse stale States.
      unsigned int                       mesh_version = 0;
      boost::signals2::scoped_connection mesh_change_connection;

      double       last_relative_change  = 0.;
      double       last_cfl              = 0.;
      unsigned int n_momentum_assemblies = 0;
    };
  } // namespace flow
} // namespace cellfront
