#pragma once

#include <cellfront/flow/owned_values.h>

#include <deal.II/base/index_set.h>

#include <deal.II/lac/trilinos_vector.h>

#include <vector>

namespace cellfront
{
  namespace flow
  {
    /// The coefficients of one step of the variable-step BDF2 scheme; see
    /// TimeHistory::coefficients().
    struct StepCoefficients
    {
      /// BDF: du/dt ~ (alpha0 u^{n+1} + alpha1 u^n + alpha2 u^{n-1}) / dt.
      double alpha0, alpha1, alpha2;
      /// Extrapolation u* = extrapolation_n u^n + extrapolation_nm1 u^{n-1}.
      double extrapolation_n, extrapolation_nm1;
      /// Pressure predictor p# = p^n + predictor_n phi^n + predictor_nm1
      /// phi^{n-1}.
      double predictor_n, predictor_nm1;
      bool   first_step;
    };

    /**
     * The solution levels the projection scheme keeps between steps (two
     * velocities, the pressure and two pressure increments, all ghosted) and
     * the scalars that go with them: the time, the step count, the last step
     * and the step scales of the increments. A copy of it is all a step needs
     * to be redone; the scalars are what a checkpoint writes beside the
     * vectors.
     */
    class TimeHistory
    {
    public:
      using VectorType = dealii::TrilinosWrappers::MPI::Vector;

      /// Size the vectors for a new mesh (their values are lost).
      void
      reinit(const dealii::IndexSet &velocity_owned,
             const dealii::IndexSet &velocity_relevant,
             const dealii::IndexSet &pressure_owned,
             const dealii::IndexSet &pressure_relevant,
             const MPI_Comm          mpi_communicator);

      /// Start at `start_time` with no step taken, from the velocity u0 (both
      /// levels) and the pressure p0, with zero increments.
      void
      start(const VectorType &u0,
            const VectorType &p0,
            const double      start_time);

      /// The coefficients of the next step, of length dt.
      StepCoefficients
      coefficients(const double dt) const;

      /// After a step of length dt with coefficients c: shift the levels and
      /// take the new velocity, increment and pressure.
      void
      push(const VectorType       &velocity,
           const VectorType       &increment,
           const VectorType       &pressure,
           const double            dt,
           const StepCoefficients &c);

      /// The vectors in the order a mesh transfer or a checkpoint keeps them.
      std::vector<const VectorType *>
      velocities() const
      {
        return {&velocity_n, &velocity_nm1};
      }
      std::vector<const VectorType *>
      pressures() const
      {
        return {&pressure_n, &increment_n, &increment_nm1};
      }

      /// Read or write the scalars (cellfront/core/archive.h).
      template <class Archive>
      void
      serialize_scalars(Archive &ar)
      {
        ar(time,
           step_number,
           previous_dt,
           increment_n_scale,
           increment_nm1_scale);
      }

      VectorType   velocity_n, velocity_nm1;
      VectorType   pressure_n, increment_n, increment_nm1;
      double       time        = 0.;
      unsigned int step_number = 0;
      /// Length of the last step (0 before the first).
      double previous_dt = 0.;
      /// Step scales dt_k / alpha0_k of the steps that made increment_n and
      /// increment_nm1 (see coefficients()).
      double increment_n_scale = 0., increment_nm1_scale = 0.;

    private:
      /// The owned increment and pressure into the ghosted history.
      CachedImport pressure_import;
    };
  } // namespace flow
} // namespace cellfront
