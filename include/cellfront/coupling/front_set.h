#pragma once

#include <cellfront/coupling/immersed_fronts.h>
#include <cellfront/coupling/immersed_membrane_set.h>
#include <cellfront/diagnostics/cell_diagnostics.h>

namespace cellfront
{
  namespace coupling
  {
    /**
     * The membrane set of a 2D scene: the cells' polyline fronts
     * (ImmersedFronts, with the semi-implicit membrane force if asked) and
     * their diagnostics (diagnostics::CellDiagnostics: cells.csv, the
     * profiles membrane-NNNNN.csv, fronts.h5, fronts-NNNNN.vtp and
     * fronts.pvd).
     */
    class FrontSet final
      : public ImmersedMembraneSet<2,
                                   ImmersedFronts<2>,
                                   diagnostics::CellDiagnostics<2>>
    {
    public:
      explicit FrontSet(const MembraneSetup<2> &setup);

      unsigned long long
      n_markers() const override;

      void
      bound_time_step(const double         h,
                      const TimeStepBound &bound) const override;

      void
      write_progress(std::ostream &line) const override;
      void
      write_frame(const unsigned int           index,
                  const double                 time,
                  const dealii::DoFHandler<2> &velocity_dofs,
                  const VectorType            &velocity,
                  const bool                   last_good) override;
      const std::vector<output_files::Kind> &
      files() const override
      {
        return output_files::cell_files(2);
      }
      std::string
      final_markers() const override;

    private:
      void
      resume_files(const unsigned int next_output) override
      {
        diagnostics.resume(next_output);
      }
      double
      write_row(const double                                    time,
                const std::vector<adhesion::MicrovilliSummary> &bonds) override;
      void
      report_shapes(const double                time,
                    dealii::ConditionalOStream &out,
                    dealii::ConditionalOStream &verbose) const override;
    };
  } // namespace coupling
} // namespace cellfront
