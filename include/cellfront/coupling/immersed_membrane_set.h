#pragma once

#include <cellfront/coupling/membrane_set.h>

namespace cellfront
{
  namespace coupling
  {
    /**
     * What the membrane sets of both dimensions do alike: a MembraneSet
     * whose markers are held by `Fronts` (ImmersedFronts<2> or
     * ImmersedSurfaces) and whose files are written by `Diagnostics`. The
     * markers' step, the forces, energy and work, going back to a saved
     * state and checkpoints of both are forwarded here; what differs
     * between the dimensions (time-step bounds, rows, frames, the report)
     * stays with FrontSet and SurfaceSet.
     */
    template <int dim, class Fronts, class Diagnostics>
    class ImmersedMembraneSet : public MembraneSet<dim>
    {
    public:
      using typename MembraneSet<dim>::Cells;
      using typename MembraneSet<dim>::VectorType;

      /// The fronts and the diagnostics are built in place from what the
      /// two callables return, so neither needs to be movable.
      template <class MakeFronts, class MakeDiagnostics>
      ImmersedMembraneSet(const MembraneSetup<dim> &setup,
                          const MakeFronts         &make_fronts,
                          const MakeDiagnostics    &make_diagnostics)
        : MembraneSet<dim>(setup)
        , fronts(make_fronts())
        , diagnostics(make_diagnostics())
      {}

      const Cells &
      cells() const override
      {
        return fronts.cells();
      }
      double
      support_radius() const override
      {
        return fronts.support_radius();
      }
      std::shared_ptr<const DeltaKernel>
      kernel() const override
      {
        return fronts.kernel();
      }
      double
      kernel_width() const override
      {
        return fronts.kernel_width();
      }
      void
      spread_forces(const dealii::AffineConstraints<double> &constraints,
                    VectorType                              &rhs) const override
      {
        fronts.spread_forces(constraints, rhs);
      }
      void
      update_forces() override
      {
        fronts.update_forces(this->bonds.get());
      }
      /// The forces at X^n, linearized for this dt with 'membrane force =
      /// semi-implicit' (with the bonds' springs if 'semi-implicit bonds').
      void
      prepare_forces(const double dt) override
      {
        update_forces();
        fronts.forces_for_step(dt, this->bonds.get());
      }
      double
      membrane_energy() const override
      {
        return fronts.membrane_energy();
      }
      double
      membrane_work() const override
      {
        return fronts.membrane_work();
      }

    protected:
      void
      begin_markers(const VectorType &velocity) override
      {
        fronts.begin_step(velocity);
      }
      void
      move_markers(const VectorType &new_velocity, const double dt) override
      {
        fronts.move_markers(new_velocity, dt);
      }
      std::any
      save_membranes() const override
      {
        return fronts.save();
      }
      void
      restore_membranes(const std::any &state) override
      {
        fronts.restore(std::any_cast<const typename Fronts::State &>(state));
      }
      void
      save(OutArchive &ar) override
      {
        ar(fronts, diagnostics);
      }
      void
      load(InArchive &ar) override
      {
        ar(fronts, diagnostics);
      }

      Fronts      fronts;
      Diagnostics diagnostics;
    };
  } // namespace coupling
} // namespace cellfront
