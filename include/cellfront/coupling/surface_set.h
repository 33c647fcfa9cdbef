#pragma once

#include <cellfront/coupling/immersed_membrane_set.h>
#include <cellfront/coupling/immersed_surfaces.h>
#include <cellfront/diagnostics/surface_diagnostics.h>

namespace cellfront
{
  namespace coupling
  {
    /**
     * The membrane set of a 3D scene: the cells' triangulated membranes and
     * nuclei (ImmersedSurfaces, explicit forces) and their diagnostics
     * (diagnostics::SurfaceDiagnostics: cells.csv, membrane-NNNN.vtp and
     * membranes.pvd), and the cells' shape and contact when the last bond
     * broke, for the report.
     */
    class SurfaceSet final
      : public ImmersedMembraneSet<3,
                                   ImmersedSurfaces,
                                   diagnostics::SurfaceDiagnostics>
    {
    public:
      explicit SurfaceSet(const MembraneSetup<3> &setup);

      unsigned long long
      n_markers() const override;

      void
      bound_time_step(const double         h,
                      const TimeStepBound &bound) const override;

      void
      detached(const std::vector<adhesion::MicrovilliSummary> &bonds) override;
      void
      write_progress(std::ostream &line) const override;
      void
      write_frame(const unsigned int           index,
                  const double                 time,
                  const dealii::DoFHandler<3> &velocity_dofs,
                  const VectorType            &velocity,
                  const bool                   last_good) override;
      const std::vector<output_files::Kind> &
      files() const override
      {
        return output_files::cell_files(3);
      }
      std::string
      final_markers() const override;

    private:
      using Base = ImmersedMembraneSet<3,
                                       ImmersedSurfaces,
                                       diagnostics::SurfaceDiagnostics>;

      /// After the membranes and diagnostics: the cells at detachment.
      void
      save(OutArchive &ar) override
      {
        Base::save(ar);
        ar(bonds_at_detachment,
           deformation_at_detachment,
           inclination_at_detachment);
      }
      void
      load(InArchive &ar) override
      {
        Base::load(ar);
        ar(bonds_at_detachment,
           deformation_at_detachment,
           inclination_at_detachment);
      }
      void
      resume_files(const unsigned int) override
      {
        diagnostics.resume();
      }
      double
      write_row(const double                                    time,
                const std::vector<adhesion::MicrovilliSummary> &bonds) override;
      void
      report_shapes(const double                time,
                    dealii::ConditionalOStream &out,
                    dealii::ConditionalOStream &verbose) const override;
      void
      report_contact(dealii::ConditionalOStream &out) const override;

      /// The bonds, D12 and theta of every cell when the last bond broke.
      std::vector<adhesion::MicrovilliSummary> bonds_at_detachment;
      std::vector<double> deformation_at_detachment, inclination_at_detachment;
    };
  } // namespace coupling
} // namespace cellfront
