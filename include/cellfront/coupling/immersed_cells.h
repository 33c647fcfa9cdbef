#pragma once

#include <cellfront/adhesion/microvilli.h>
#include <cellfront/coupling/delta_coupling.h>
#include <cellfront/front/cell_population.h>

#include <deal.II/base/parameter_acceptor.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_precondition.h>
#include <deal.II/lac/trilinos_sparse_matrix.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/fe/fe_q.h>

#include <memory>
#include <string>
#include <vector>

namespace cellfront
{
  namespace flow
  {
    template <int dim>
    class NavierStokesProjection;
  }

  namespace coupling
  {
    /// Choices of the front-fluid coupling, shared by all cells of a scene.
    class CouplingParameters : public dealii::ParameterAcceptor
    {
    public:
      CouplingParameters();

      std::string  method              = "regularized delta";
      double       kernel_width_factor = 1.;
      unsigned int quadrature_points   = 4;
      std::string  indicator           = "smoothed distance";
      double       band_margin         = 2.;
      double       maximum_area_change = 0.05;
      bool         conserve_area       = true;
    };

    /**
     * The cells of a scene coupled to the flow: membrane forces spread onto
     * the momentum equation, markers moved with the interpolated velocity
     * (Heun's method, second order), indicator functions of cytoplasm and
     * nucleus for the material fields, the refinement band around the
     * fronts, and the stability checks. All fronts live, replicated, on every
     * rank.
     */
    template <int dim>
    class ImmersedCells
    {
    public:
      ImmersedCells(std::vector<front::Cell<dim>> cells,
                    const CouplingParameters     &parameters);

      /// Bind to the flow solver's velocity space (of polynomial degree
      /// `degree`; its dofs may not be distributed yet); h_cell is the edge of
      /// the finest cells (the kernel width follows from both).
      void
      attach(const dealii::DoFHandler<dim> &velocity_dofs,
             const unsigned int             degree,
             const double                   h_cell,
             const bool                     periodic_in_x);

      /// The 'poisson' indicator: solve lap I = div G for cytoplasm and
      /// nucleus at the current markers (nothing for the other methods).
      /// Collective; call before the flow step that uses rho and mu.
      void
      update_indicators();

      /// The mesh changed: the Poisson indicator's space must be rebuilt.
      void
      mesh_changed()
      {
        indicator_space_valid = false;
      }

      /// Give every membrane microvilli that bond to the ligand wall.
      void
      enable_adhesion(const adhesion::AdhesionParameters &parameters,
                      const Units                        &units);

      /// Adhesion state of every cell (empty without a ligand wall).
      std::vector<adhesion::MicrovilliSummary>
      adhesion_summaries() const;

      /// Adhesion force at every marker of all fronts (zero on nuclei and
      /// without adhesion), per unit depth in solver units.
      std::vector<dealii::Tensor<1, dim>>
      adhesion_forces() const;

      /// The outer fluid's tangential stress t . mu0 (grad u + grad u^T) n
      /// at every marker of all fronts, evaluated on the outward normal at
      /// the kernel's edge (2 h_e from the front, where the regularized
      /// force no longer acts). Collective; `velocity` is ghosted.
      std::vector<double>
      fluid_tangential_stress(
        const dealii::TrilinosWrappers::MPI::Vector &velocity,
        const double                                 plasma_viscosity) const;

      /// True if the cells carry microvilli.
      bool
      adhesive() const
      {
        return !microvilli.empty();
      }

      /// At X^n: coupling weights, membrane and adhesion forces, u^n(X^n).
      void
      prepare_step(const dealii::TrilinosWrappers::MPI::Vector &velocity);

      /// Add the forces prepared for this step to a momentum right-hand side.
      void
      spread_forces(const dealii::AffineConstraints<double> &constraints,
                    dealii::TrilinosWrappers::MPI::Vector   &rhs) const;

      /// Move the markers with u^{n+1} (Heun), then check the fronts; throws
      /// with a clear message if a front tangles, leaves the channel, or its
      /// area drifts more than allowed.
      void
      finish_step(const dealii::TrilinosWrappers::MPI::Vector &new_velocity,
                  const double                                 dt);

      /// Indicator functions of cytoplasm and nucleus at points of a cell.
      void
      indicators(
        const typename dealii::Triangulation<dim>::active_cell_iterator &cell,
        const std::vector<dealii::Point<dim>>                           &points,
        std::vector<double> &cytoplasm,
        std::vector<double> &nucleus) const;

      /// Flag cells of the triangulation: refine to max_level within the
      /// band around every front, coarsen elsewhere down to min_level.
      /// Returns true if any flag was set.
      bool
      mark_band(dealii::parallel::distributed::Triangulation<dim> &tria,
                const unsigned int                                 min_level,
                const unsigned int max_level) const;

      /// True once a marker has moved by more than the band margin since the
      /// last call to band_rebuilt().
      bool
      needs_remesh() const;
      void
      band_rebuilt();

      const std::vector<front::Cell<dim>> &
      cells() const
      {
        return cell_list;
      }
      /// Tensions of every membrane segment at the last prepare_step().
      const std::vector<double> &
      tensions() const
      {
        return segment_tensions;
      }
      const std::vector<dealii::Tensor<1, dim>> &
      forces() const
      {
        return marker_forces;
      }
      /// Marker velocities u^{n+1}(X^{n+1}) estimate of the last step.
      const std::vector<dealii::Tensor<1, dim>> &
      marker_velocities() const
      {
        return last_velocities;
      }
      double
      kernel_width() const
      {
        return h_e;
      }

    private:
      std::vector<dealii::Point<dim>>
      all_markers() const;
      void
      set_all_markers(const std::vector<dealii::Point<dim>> &x);
      double
      band_width() const;

      std::vector<front::Cell<dim>>       cell_list;
      const CouplingParameters           &parameters;
      std::unique_ptr<DeltaCoupling<dim>> coupling;
      double                              h_e    = 0.;
      double                              h_cell = 0.;

      std::vector<dealii::Point<dim>>     markers_n;
      std::vector<dealii::Tensor<1, dim>> velocity_n;
      std::vector<dealii::Tensor<1, dim>> marker_forces;
      std::vector<double>                 segment_tensions;
      std::vector<dealii::Tensor<1, dim>> last_velocities;
      std::vector<dealii::Point<dim>>     markers_at_remesh;

      std::unique_ptr<adhesion::BondKinetics> bond_kinetics;
      std::vector<adhesion::Microvilli<dim>>  microvilli;
      /// Adds the adhesion forces to a vector over all fronts' markers.
      void
      add_adhesion_forces(std::vector<dealii::Tensor<1, dim>> &forces) const;

      // The Poisson indicator: Q1 fields on the flow's mesh.
      void
                                                setup_indicator_space();
      bool                                      periodic              = false;
      bool                                      indicator_space_valid = false;
      const dealii::DoFHandler<dim>            *velocity_dofs_ptr     = nullptr;
      dealii::FE_Q<dim>                         fe_indicator{1};
      std::unique_ptr<dealii::DoFHandler<dim>>  indicator_dofs;
      dealii::AffineConstraints<double>         indicator_constraints;
      dealii::TrilinosWrappers::SparseMatrix    indicator_matrix;
      dealii::TrilinosWrappers::PreconditionAMG indicator_preconditioner;
      dealii::TrilinosWrappers::MPI::Vector     cytoplasm_field, nucleus_field;
    };
  } // namespace coupling
} // namespace cellfront
