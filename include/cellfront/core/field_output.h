#pragma once

#include <cellfront/core/units.h>

#include <deal.II/lac/trilinos_vector.h>

#include <deal.II/dofs/dof_handler.h>

#include <string>
#include <utility>
#include <vector>

namespace cellfront
{
  /**
   * Velocity and pressure fields as ParaView files (one .pvtu per output,
   * a .pvd time series), in the file's units: um/s and Pa in physical mode.
   */
  template <int dim>
  class FieldOutput
  {
  public:
    using VectorType = dealii::TrilinosWrappers::MPI::Vector;

    FieldOutput(const std::string &directory,
                const std::string &name,
                const Units       &units);

    /// Write output number `index` at time t (solver units); with
    /// `time_series` it also enters the .pvd record. Returns the file
    /// written (its .pvtu record).
    std::string
    write(const dealii::DoFHandler<dim> &velocity_dofs,
          const VectorType              &velocity,
          const dealii::DoFHandler<dim> &pressure_dofs,
          const VectorType              &pressure,
          const double                   time,
          const unsigned int             index,
          const bool                     time_series = true,
          const std::string             &name_suffix = "");

    /// Read or write the time series' records (checkpoints:
    /// cellfront/core/archive.h).
    template <class Archive>
    void
    serialize(Archive &ar)
    {
      ar(pvd_records);
    }

  private:
    std::string                                 directory, name;
    const Units                                &units;
    std::vector<std::pair<double, std::string>> pvd_records;
  };
} // namespace cellfront
