#pragma once

#include <cellfront/adhesion/cell_adhesion.h>
#include <cellfront/core/archive.h>
#include <cellfront/core/output_files.h>
#include <cellfront/coupling/coupling_parameters.h>
#include <cellfront/coupling/delta_kernel.h>
#include <cellfront/coupling/indicator.h>
#include <cellfront/front/cell_population.h>

#include <deal.II/base/conditional_ostream.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <deal.II/dofs/dof_handler.h>

#include <any>
#include <functional>
#include <memory>
#include <ostream>
#include <string>
#include <vector>

namespace cellfront
{
  class Units;
  class SimulationControl;

  namespace coupling
  {
    /// What a membrane set is built from: the scene's parameters (which
    /// outlive it) and the flow's velocity space.
    template <int dim>
    struct MembraneSetup
    {
      const front::CellPopulation<dim>   *population = nullptr;
      const CouplingParameters           *coupling   = nullptr;
      const adhesion::AdhesionParameters *adhesion   = nullptr;
      const SimulationControl            *control    = nullptr;
      const Units                        *units      = nullptr;
      /// The velocity space of degree `velocity_degree` (dofs may not be
      /// distributed yet) and the edge of the finest cells at the
      /// membranes: the kernel width follows from both.
      const dealii::DoFHandler<dim> *velocity_dofs   = nullptr;
      unsigned int                   velocity_degree = 2;
      double                         finest_cell     = 0.;
      /// The plasma's viscosity mu0 (the material's reference, the file's
      /// units) and in solver units (for the fluid stress at the fronts).
      double reference_viscosity     = 1.;
      double solver_plasma_viscosity = 1.;
      /// The channel's height (solver units), for the ligand wall.
      double channel_height = 0.;
      /// Where the diagnostics go, and whether they go on from a checkpoint.
      std::string directory;
      bool        resuming = false;
    };

    /**
     * The cells of a scene, immersed in the flow, in either dimension: what
     * one time step does with them, the bounds they put on its size, going
     * back to the state before a failed step, checkpoints, energy and work,
     * and their diagnostics (time series, progress line, output frames, the
     * numbers of the report) with the names of their files. One
     * implementation per dimension: polyline fronts in 2D (FrontSet),
     * triangulated membranes in 3D (SurfaceSet); create_membrane_set()
     * builds the scene's. The bonds (adhesion::CellAdhesion), which work in
     * any dimension, are held here, built if the scene has a ligand wall.
     */
    template <int dim>
    class MembraneSet
    {
    public:
      using Cells      = front::CellsOf<dim>;
      using VectorType = dealii::TrilinosWrappers::MPI::Vector;
      /// Offer a time-step bound and what it comes from ("membrane", ...).
      using TimeStepBound = std::function<void(double, const char *)>;

      explicit MembraneSet(const MembraneSetup<dim> &setup);
      virtual ~MembraneSet();

      virtual const Cells &
      cells() const = 0;
      /// The bonds (null without adhesion).
      adhesion::CellAdhesion<dim> *
      adhesion() const
      {
        return bonds.get();
      }
      /// Markers of all membranes and nuclei.
      virtual unsigned long long
      n_markers() const = 0;

      /// How far the kernel reaches from a marker, the kernel and its width
      /// h_e (for the indicator and the band).
      virtual double
      support_radius() const = 0;
      virtual std::shared_ptr<const DeltaKernel>
      kernel() const = 0;
      virtual double
      kernel_width() const = 0;

      /// @name One time step, in order (doc/architecture.md, "One time step")
      /// @{
      /// Coupling weights at X^n and u^n(X^n); then the indicator (if any),
      /// which rho and mu read during the flow step.
      void
      begin_step(const VectorType &velocity, Indicator<dim> *indicator);
      /// The forces the flow step of size dt spreads: membranes and bonds at
      /// X^n (with 'semi-implicit': linearized for this dt).
      virtual void
      prepare_forces(const double dt)
        = 0;
      /// Spread them onto a momentum right-hand side (the flow's force
      /// callback; not compressed).
      virtual void
      spread_forces(const dealii::AffineConstraints<double> &constraints,
                    VectorType                              &rhs) const = 0;
      /// Move the markers with u^{n+1} (Heun; throws if the membranes are
      /// no longer sound), then the bonds evolve, break and form at
      /// X^{n+1}.
      void
      finish_step(const VectorType &new_velocity, const double dt);
      /// @}

      /// The forces at the current markers and bonds, and the work up to
      /// them: once per state (the cached update of each implementation).
      virtual void
      update_forces()
        = 0;

      /// Offer the bounds of the explicit membrane, bending and bond forces
      /// on the step, on cells of size h at the membranes.
      virtual void
      bound_time_step(const double h, const TimeStepBound &bound) const = 0;

      /// What a retried step goes back to: markers and bonds.
      struct State
      {
        std::any                                    membranes;
        typename adhesion::CellAdhesion<dim>::State bonds;
      };
      State
      save() const;
      void
      restore(const State &state);

      /// Checkpoints (cellfront/core/archive.h): the membranes, the bonds,
      /// the diagnostics' records and what the report needs.
      template <class Archive>
      void
      serialize(Archive &ar)
      {
        if constexpr (Archive::is_loading)
          load(ar);
        else
          save(ar);
        if (bonds)
          ar(*bonds);
        ar(deformation_history, initial_energy, initial_bonds);
      }
      /// After a checkpoint was read: the forces at the read markers, and
      /// the files continued from their state there (the next output
      /// numbered `next_output`).
      void
      resume(const unsigned int next_output);

      /// The membranes' stored energy (elastic and bending) and the work
      /// their forces did on the fluid since the start.
      virtual double
      membrane_energy() const = 0;
      virtual double
      membrane_work() const = 0;

      /// The bonds of every cell (empty without adhesion).
      std::vector<adhesion::MicrovilliSummary>
      bond_summaries() const;

      /// @name Diagnostics
      /// @{
      /// At the start of a run (not a resumed one): the first row of the
      /// time series, and the bonds at the start.
      void
      start(const double time, dealii::ConditionalOStream &out);
      /// One row per cell of the time series (`bonds`: bond_summaries()).
      void
      write_time_series(const double                                    time,
                        const std::vector<adhesion::MicrovilliSummary> &bonds);
      /// The last bond broke at this step.
      virtual void
      detached(const std::vector<adhesion::MicrovilliSummary> &)
      {}
      /// The cells' fields of the progress line (after write_time_series()).
      virtual void
      write_progress(std::ostream &line) const = 0;
      /// The membranes' files of output `index` (with the fluid's velocity);
      /// with `last_good` the state a failed run went back to.
      virtual void
      write_frame(const unsigned int             index,
                  const double                   time,
                  const dealii::DoFHandler<dim> &velocity_dofs,
                  const VectorType              &velocity,
                  const bool                     last_good)
        = 0;
      /// The kinds of files the diagnostics write.
      virtual const std::vector<output_files::Kind> &
      files() const = 0;
      /// What the cells did, for the end of the run.
      void
      report(const double                time,
             dealii::ConditionalOStream &out,
             dealii::ConditionalOStream &verbose) const;
      /// Sums of the marker coordinates with 17 digits.
      virtual std::string
      final_markers() const = 0;
      /// @}

    protected:
      /// For the constructors of the implementations, once cells() holds
      /// the cells: the bonds, and the forces and energy at the start.
      void
      start_membranes();

      /// The bonds' bound for bound_time_step(): dt <= c_b scale / k_max
      /// (k_max: the stiffest bonded cluster; scale: mu0 in 2D, mu h in
      /// 3D), c_b 'bond stability constant', times 'semi-implicit bond
      /// step factor' when the bonds' springs are in the semi-implicit
      /// force. Nothing without bonds or with c_b = 0.
      void
      bound_by_bonds(const double scale, const TimeStepBound &bound) const;

      virtual void
      begin_markers(const VectorType &velocity)
        = 0;
      virtual void
      move_markers(const VectorType &new_velocity, const double dt)
        = 0;
      virtual std::any
      save_membranes() const = 0;
      virtual void
      restore_membranes(const std::any &state)
        = 0;
      /// The membranes, their diagnostics and what only their report needs.
      virtual void
      save(OutArchive &ar)
        = 0;
      virtual void
      load(InArchive &ar)
        = 0;
      virtual void
      resume_files(const unsigned int next_output)
        = 0;
      /// One row of the time series; returns D of the first cell.
      virtual double
      write_row(const double                                    time,
                const std::vector<adhesion::MicrovilliSummary> &bonds)
        = 0;
      /// The report's lines on the cells' shapes, and on their contact
      /// (with adhesion).
      virtual void
      report_shapes(const double                time,
                    dealii::ConditionalOStream &out,
                    dealii::ConditionalOStream &verbose) const = 0;
      virtual void
      report_contact(dealii::ConditionalOStream &) const
      {}

      const MembraneSetup<dim>                     setup;
      std::unique_ptr<adhesion::CellAdhesion<dim>> bonds;
      /// The bonds at the start (for the report).
      std::vector<adhesion::MicrovilliSummary> initial_bonds;

    private:
      /// The membranes' energy at the start, and D of the first cell at
      /// every row of the time series.
      double              initial_energy = 0.;
      std::vector<double> deformation_history;
    };

    /// Before any work: refuse, naming the entry, what the cells of this
    /// dimension cannot have (`has_cells`: the scene has cells).
    template <int dim>
    void
    check_membrane_options(const CouplingParameters           &coupling,
                           const adhesion::AdhesionParameters &adhesion,
                           const bool                          has_cells);
    template <>
    void
    check_membrane_options<2>(const CouplingParameters &,
                              const adhesion::AdhesionParameters &,
                              const bool);
    template <>
    void
    check_membrane_options<3>(const CouplingParameters &,
                              const adhesion::AdhesionParameters &,
                              const bool);

    /// The scene's membrane set (one implementation per dimension).
    template <int dim>
    std::unique_ptr<MembraneSet<dim>>
    create_membrane_set(const MembraneSetup<dim> &setup);
    template <>
    std::unique_ptr<MembraneSet<2>>
    create_membrane_set<2>(const MembraneSetup<2> &setup);
    template <>
    std::unique_ptr<MembraneSet<3>>
    create_membrane_set<3>(const MembraneSetup<3> &setup);
  } // namespace coupling
} // namespace cellfront
