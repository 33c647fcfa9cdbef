#pragma once

#include <cellfront/adhesion/bond_kinetics.h>
#include <cellfront/core/units.h>
#include <cellfront/front/semi_implicit_membrane.h>

#include <deal.II/base/parameter_acceptor.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <vector>

namespace cellfront
{
  namespace front
  {
    template <int dim>
    class Front;
  }

  namespace adhesion
  {
    template <int dim>
    class LigandWall;

    /// The ligand wall, the microvilli and their bonds (doc/model.md,
    /// "Adhesion"). Values in the units of the paper's Table 1.
    class AdhesionParameters : public dealii::ParameterAcceptor
    {
    public:
      AdhesionParameters();

      bool
      enabled() const
      {
        return ligand_wall != "none";
      }

      /// Bond parameters in SI units.
      BondParameters
      bond_parameters() const;

      std::string  ligand_wall      = "none";
      unsigned int n_microvilli     = 60;
      double       depth_spacing_um = 0.;

    private:
      std::string spring_form           = "paper";
      double      ligand_density        = 1e4;     // 1/um^2
      double      receptor_density      = 1e3;     // 1/um^2
      double      forward_rate          = 1e-11;   // m^2/s
      double      reverse_rate          = 1.;      // 1/s
      double      bond_stiffness        = 5300.;   // pN/um
      double      transition_stiffness  = 100.;    // pN/um
      double      microvillus_stiffness = 210.;    // pN/um
      double      microvillus_radius    = 0.1;     // um
      double      microvillus_length    = 0.5;     // um
      double      bond_length           = 0.1;     // um
      double      formation_tolerance   = 0.;      // relative to l_b0
      double      boltzmann             = 1.4e-23; // J/K
      double      temperature           = 310.;    // K
    };

    /// The adhesion state of one cell, for the time series and the report.
    struct MicrovilliSummary
    {
      unsigned int bonded;
      double       bonds;
      double       trailing_edge;          ///< smallest x of a bonded base
      double       leading_edge;           ///< largest x of a bonded base
      double       max_force;              ///< largest cluster force [N]
      unsigned int ruptures;               ///< clusters broken so far
      unsigned int trailing_ruptures;      ///< of which none bonded behind
      unsigned int formed;                 ///< clusters formed after the start
      bool         first_rupture_trailing; ///< the first rupture was rearmost
    };

    /**
     * The microvilli of one cell membrane: N_mv material points at equal
     * reference arc spacing, each either free (tip at base + l_mv0 n) or
     * bonded to its anchor on the ligand wall with a bond density N_b. A
     * cluster forms when the tip comes within l_b0 of the wall, starting at
     * the equilibrium density of its bond length, and breaks when
     * n_b = N_b pi r_mv^2 < 1; a broken microvillus may bond again.
     * Positions in solver units, kinetics in SI.
     */
    template <int dim>
    class Microvilli
    {
    public:
      Microvilli(const front::Front<dim> &membrane,
                 const unsigned int       n_microvilli,
                 const double             depth_spacing_m,
                 const BondKinetics      &kinetics,
                 const LigandWall<dim>   &wall,
                 const Units             &units);

      /// Form new clusters where tips reach the wall (at the current
      /// membrane positions).
      void
      form_bonds(const front::Front<dim> &membrane);

      /// Evolve every cluster over dt (solver units) at the current
      /// membrane positions; break those with fewer than one bond; then form
      /// new ones.
      void
      advance(const front::Front<dim> &membrane, const double dt);

      /// Add the adhesion forces (per unit depth, solver units) to the
      /// membrane's marker forces, at the base's two markers.
      void
      add_forces(const front::Front<dim> &membrane,
                 dealii::Tensor<1, dim>  *marker_forces) const;

      /// The bonded clusters as springs on the membrane's markers: the
      /// stiffness -d(force)/d(base) of each cluster (per unit depth,
      /// solver units, symmetrized and clipped to positive semidefinite),
      /// for the semi-implicit force (front/semi_implicit_membrane.h).
      void
      add_springs(const front::Front<dim>              &membrane,
                  std::vector<front::PointSpring<dim>> &springs) const;

      MicrovilliSummary
      summary(const front::Front<dim> &membrane) const;

      /// Read or write the state of every microvillus and the counts
      /// (checkpoints: cellfront/core/archive.h).
      template <class Archive>
      void
      serialize(Archive &ar)
      {
        ar(microvilli,
           n_ruptures,
           n_trailing_ruptures,
           n_formed,
           first_rupture_trailing,
           depth_spacing);
      }

    private:
      struct Microvillus
      {
        unsigned int segment;
        double       fraction;
        bool         bonded  = false;
        double       anchor  = 0.; ///< wall coordinate of the anchor [m]
        double       density = 0.; ///< N_b [1/m^2]

        template <class Archive>
        void
        serialize(Archive &ar)
        {
          ar(segment, fraction, bonded, anchor, density);
        }
      };

      /// The base of a microvillus on the membrane, in metres.
      dealii::Point<dim>
      base(const front::Front<dim> &membrane, const Microvillus &m) const;
      /// Bond length of a bonded microvillus at its current base.
      double
      bond_length(const dealii::Point<dim> &base_m, const Microvillus &m) const;
      /// Force of a bonded cluster on its base [N], towards the anchor.
      dealii::Tensor<1, dim>
      cluster_force(const dealii::Point<dim> &base_m,
                    const Microvillus        &m) const;

      /// Metres per solver length.
      double
      metres() const
      {
        return units.length_scale * 1e-6;
      }

      std::vector<Microvillus> microvilli;
      const BondKinetics      &kinetics;
      const LigandWall<dim>   &wall;
      const Units             &units;
      unsigned int             n_ruptures = 0, n_trailing_ruptures = 0;
      unsigned int             n_formed               = 0;
      bool                     first_rupture_trailing = false;
      double                   depth_spacing; ///< [m]
    };
  } // namespace adhesion
} // namespace cellfront
