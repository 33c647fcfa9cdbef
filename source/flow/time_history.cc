#include <cellfront/flow/time_history.h>

#include <deal.II/base/exceptions.h>

namespace cellfront
{
  namespace flow
  {
    using namespace dealii;

    void
    TimeHistory::reinit(const IndexSet &velocity_owned,
                        const IndexSet &velocity_relevant,
                        const IndexSet &pressure_owned,
                        const IndexSet &pressure_relevant,
                        const MPI_Comm  mpi_communicator)
    {
      velocity_n.reinit(velocity_owned, velocity_relevant, mpi_communicator);
      velocity_nm1.reinit(velocity_n);
      pressure_n.reinit(pressure_owned, pressure_relevant, mpi_communicator);
      increment_n.reinit(pressure_n);
      increment_nm1.reinit(pressure_n);
    }



    void
    TimeHistory::start(const VectorType &u0,
                       const VectorType &p0,
                       const double      start_time)
    {
      time                = start_time;
      step_number         = 0;
      previous_dt         = 0.;
      increment_n_scale   = 0.;
      increment_nm1_scale = 0.;
      velocity_n          = u0;
      velocity_nm1        = u0;
      pressure_n          = p0;
      increment_n         = 0.;
      increment_nm1       = 0.;
    }



    StepCoefficients
    TimeHistory::coefficients(const double dt) const
    {
      StepCoefficients c;
      c.first_step = (step_number == 0);
      if (c.first_step)
        {
          // BDF1, u* = u^n, p# = p^n.
          c.alpha0            = 1.;
          c.alpha1            = -1.;
          c.alpha2            = 0.;
          c.extrapolation_n   = 1.;
          c.extrapolation_nm1 = 0.;
          c.predictor_n       = 0.;
          c.predictor_nm1     = 0.;
          return c;
        }
      Assert(previous_dt > 0, ExcInternalError());

      // Variable-step BDF2 on t^{n-1}, t^n, t^{n+1} with omega = dt_{n+1} /
      // dt_n (dt = dt_{n+1} the new step, dt_n = previous_dt):
      //   du/dt(t^{n+1}) = (alpha0 u^{n+1} + alpha1 u^n + alpha2 u^{n-1}) / dt
      //                    + O(dt^2),
      //   alpha0 = (1 + 2 omega) / (1 + omega), alpha1 = -(1 + omega),
      //   alpha2 = omega^2 / (1 + omega),
      // and the linear extrapolation to t^{n+1},
      //   u* = (1 + omega) u^n - omega u^{n-1} = u(t^{n+1}) + O(dt^2).
      // For omega = 1 these are exactly 3/2, -2, 1/2 and 2, -1.
      const double omega  = dt / previous_dt;
      c.alpha0            = (1. + 2. * omega) / (1. + omega);
      c.alpha1            = -(1. + omega);
      c.alpha2            = omega * omega / (1. + omega);
      c.extrapolation_n   = 1. + omega;
      c.extrapolation_nm1 = -omega;

      // Pressure predictor. The increment phi^k of step k (length dt_k, BDF
      // coefficient alpha0_k) projects the momentum solution u~^k, which is
      // what the history stores, onto the divergence-free field
      //   u^k = u~^k - s_k / chi grad phi^k,  s_k = dt_k / alpha0_k
      // (from (grad phi, grad q) = -(alpha0_k chi / dt_k) (div u~^k, q)).
      // The incremental scheme of Guermond, Minev and Shen (2006) applies
      // BDF2 to the divergence-free u^k with the pressure p^n in the
      // momentum equation; putting u~^k in its place (rho = chi) moves the
      // gradients into the pressure:
      //   p# = p^n - (alpha1 s_n phi^n + alpha2 s_{n-1} phi^{n-1}) / dt
      //      = p^n + (1 + omega) s_n / dt phi^n
      //            - omega^2 / (1 + omega) s_{n-1} / dt phi^{n-1}.
      // That scheme is second order in the velocity for varying steps too
      // (with step ratios below 1 + sqrt(2), where variable-step BDF2 is
      // zero-stable), as for a constant one, and so is this one. For a
      // constant step s_k = dt / (3/2), which gives the p# = p^n + 4/3 phi^n
      // - 1/3 phi^{n-1} of Guermond and Salgado (2009). The first (BDF1) step's
      // increment is given s_1 = dt_1 / (3/2) as well (not dt_1 / 1), as the
      // constant-step scheme always did; this differs only in one step's O(dt)
      // pressure predictor error, which the projection removes up to O(dt^2).
      // Note that the predictor weights do not sum to 1 for omega != 1:
      // p# is not an extrapolation of the pressure, and the weights (1 +
      // omega, -omega) of u* would not be the right ones here.
      c.predictor_n   = -c.alpha1 * increment_n_scale / dt;
      c.predictor_nm1 = -c.alpha2 * increment_nm1_scale / dt;
      return c;
    }



    void
    TimeHistory::push(const VectorType       &velocity,
                      const VectorType       &increment,
                      const VectorType       &pressure,
                      const double            dt,
                      const StepCoefficients &c)
    {
      velocity_nm1  = velocity_n;
      velocity_n    = velocity;
      increment_nm1 = increment_n;
      pressure_import.copy(increment, increment_n);
      increment_nm1_scale = increment_n_scale;
      // The first step's increment is scaled as a BDF2 step's: see
      // coefficients().
      increment_n_scale = dt / (c.first_step ? 1.5 : c.alpha0);
      pressure_import.copy(pressure, pressure_n);
      time += dt;
      previous_dt = dt;
      ++step_number;
    }
  } // namespace flow
} // namespace cellfront
