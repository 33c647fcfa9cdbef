#pragma once

namespace cellfront
{
  namespace adhesion
  {
    /**
     * Receptor-ligand bonds at a microvillus tip: Dembo et al. (1988)
     * kinetics with the slip-bond sign (doc/model.md) and the microvillus
     * and bond springs in series. SI units throughout (m, s, N, J); the
     * defaults are the source paper's Table 1.
     */
    struct BondParameters
    {
      double ligand_density        = 1e4 * 1e12;      ///< N_l [1/m^2]
      double receptor_density      = 1e3 * 1e12;      ///< N_r [1/m^2]
      double forward_rate          = 1e-11;           ///< k_f0 [m^2/s]
      double reverse_rate          = 1.;              ///< k_r0 [1/s]
      double bond_stiffness        = 5300e-12 / 1e-6; ///< k_b [N/m]
      double transition_stiffness  = 100e-12 / 1e-6;  ///< k_ts [N/m]
      double microvillus_stiffness = 210e-12 / 1e-6;  ///< k_mv [N/m]
      double microvillus_radius    = 0.1e-6;          ///< r_mv [m]
      double microvillus_length    = 0.5e-6;          ///< l_mv0 [m]
      double bond_length           = 0.1e-6;          ///< l_b0 [m]
      /// A free microvillus bonds when its tip is within
      /// (1 + formation_tolerance) l_b0 of the wall (the paper: within l_b0).
      double formation_tolerance = 0.;
      double thermal_energy      = 1.4e-23 * 310.; ///< k_B T [J]
      /// Force balance of the two springs: false = the paper's eq. (16),
      /// true = with n_b k_b in place of k_b (doc/model.md).
      bool balanced = false;
    };

    class BondKinetics
    {
    public:
      explicit BondKinetics(const BondParameters &parameters)
        : p(parameters)
      {}

      /// Bond length l_b for a base-to-anchor distance l_x (eq. 16, or its
      /// balanced form with n_b bonds).
      double
      bond_length(const double l_x, const double n_bonds) const;

      /// Forward and reverse rates at bond length l_b (eq. 15, slip sign).
      double
      forward(const double l_b) const;
      double
      reverse(const double l_b) const;

      /// dN_b/dt of eq. (14).
      double
      rate(const double N_b, const double l_b) const;

      /// The equilibrium bond density at bond length l_b: the root of
      /// k_f (N_l - N)(N_r - N) - k_r N = 0 in [0, min(N_l, N_r)].
      double
      equilibrium(const double l_b) const;

      /// Advance N_b over dt at fixed l_b by classical RK4, in as many equal
      /// sub-steps as |d rate/dN| dt demands (at most 0.1 per sub-step).
      /// When even the slowest relaxation on [0, N_r] takes fewer than
      /// dt / 40, N_b is set to the equilibrium (exact to exp(-40)) and 0
      /// is returned; otherwise the number of sub-steps.
      unsigned int
      advance(double &N_b, const double l_b, const double dt) const;

      /// One classical RK4 step of length h at fixed l_b.
      double
      rk4_step(const double N_b, const double l_b, const double h) const;

      /// Bonds in a cluster, n_b = N_b pi r_mv^2.
      double
      bonds(const double N_b) const;

      /// Magnitude of the force of a cluster of n_b bonds at bond length l_b,
      /// n_b k_b (l_b - l_b0) (positive: pulls the base to the anchor).
      double
      force(const double n_bonds, const double l_b) const;

      const BondParameters &
      parameters() const
      {
        return p;
      }

    private:
      BondParameters p;
    };
  } // namespace adhesion
} // namespace cellfront
