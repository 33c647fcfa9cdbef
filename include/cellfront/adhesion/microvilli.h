#pragma once

#include <cellfront/adhesion/bond_kinetics.h>
#include <cellfront/core/units.h>
#include <cellfront/front/semi_implicit_membrane.h>
#include <cellfront/front/triangulated_surface.h>

#include <deal.II/base/parameter_acceptor.h>
#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <string>
#include <type_traits>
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
      /// 3D: microvilli per membrane area [1/um^2]; 0: n_microvilli.
      double microvillus_density = 0.;
      /// 3D: radius [um] over which a bonded microvillus passes its force to
      /// the membrane; 0: a point force on its triangle.
      double load_radius_um = 0.;
      /// 3D: turn of the microvilli's lattice about the floor's normal
      /// [deg].
      double lattice_rotation_deg = 0.;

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
      double       trailing_edge; ///< smallest x of a bonded base
      double       leading_edge;  ///< largest x of a bonded base
      double       near_side;     ///< 3D: smallest z of one
      double       far_side;      ///< 3D: largest z of one
      /// 3D: area of the convex hull of the bonded bases' wall points (the
      /// footprint of the bonds); 2D: leading - trailing edge.
      double footprint;
      /// The membrane within a microvillus's reach of the wall, l_mv0 + l_b0
      /// (3D: area, 2D: the length of that part of the front).
      double       contact;
      double       max_force;              ///< largest cluster force [N]
      unsigned int ruptures;               ///< clusters broken so far
      unsigned int trailing_ruptures;      ///< of which none bonded behind
      unsigned int formed;                 ///< clusters formed after the start
      bool         first_rupture_trailing; ///< the first rupture was rearmost

      template <class Archive>
      void
      serialize(Archive &ar)
      {
        ar(bonded, bonds, trailing_edge, leading_edge, near_side, far_side);
        ar(footprint, contact, max_force, ruptures, trailing_ruptures);
        ar(formed, first_rupture_trailing);
      }
    };

    /// The membrane that carries the microvilli: a polyline in 2D, a
    /// triangulated surface in 3D.
    template <int dim>
    using MembraneOf = std::
      conditional_t<dim == 2, front::Front<2>, front::TriangulatedSurface>;

    /// Where a microvillus sits on its membrane, as a material point: in 2D
    /// a fraction of a segment, in 3D barycentric weights in a triangle.
    struct ArcPoint
    {
      unsigned int segment;
      double       fraction;
    };
    template <int dim>
    using MembranePoint
      = std::conditional_t<dim == 2, ArcPoint, front::SurfacePoint>;

    /**
     * The microvilli of one cell membrane, each either free (tip at base +
     * l_mv0 n) or bonded to its anchor on the ligand wall with a bond density
     * N_b. In 2D: N_mv material points at equal reference arc spacing, each
     * standing for a row of microvilli `depth spacing` apart (forces per unit
     * depth). In 3D: N_mv points spread evenly over the membrane
     * (front::evenly_spread_points()), each one microvillus (forces in
     * newtons, no depth spacing). A cluster forms when the tip comes within
     * l_b0 of the wall, starting at the equilibrium density of its bond
     * length, and breaks when n_b = N_b pi r_mv^2 < 1; a broken microvillus
     * may bond again. Positions in solver units, kinetics in SI.
     */
    template <int dim>
    class Microvilli
    {
    public:
      using Membrane = MembraneOf<dim>;

      /// `depth_spacing_m`: 2D only (0: the arc spacing). `lattice_rotation`
      /// [rad]: in 3D the turn of front::evenly_spread_points(), in 2D the
      /// shift of the rows by its share of the perimeter. `load_radius_m`:
      /// 3D only (0: a point force on the base's triangle).
      Microvilli(const Membrane        &membrane,
                 const unsigned int     n_microvilli,
                 const double           depth_spacing_m,
                 const BondKinetics    &kinetics,
                 const LigandWall<dim> &wall,
                 const Units           &units,
                 const double           load_radius_m    = 0.,
                 const double           lattice_rotation = 0.);

      /// Form new clusters where tips reach the wall (at the current
      /// membrane positions).
      void
      form_bonds(const Membrane &membrane);

      /// Evolve every cluster over dt (solver units) at the current
      /// membrane positions; break those with fewer than one bond; then form
      /// new ones.
      void
      advance(const Membrane &membrane, const double dt);

      /// Add the adhesion forces (solver units; per unit depth in 2D) to the
      /// membrane's marker forces, shared by the markers around the base
      /// with its weights (two in 2D, three in 3D), or in 3D with a load
      /// radius a by the vertices within a of the base, with weights
      /// A_v (1 - r^2/a^2)^2 (A_v: a third of the adjacent triangles' area)
      /// normalized to one.
      void
      add_forces(const Membrane         &membrane,
                 dealii::Tensor<1, dim> *marker_forces) const;

      /// The bonded clusters as springs on the membrane's markers: the
      /// stiffness -d(force)/d(base) of each cluster (per unit depth,
      /// solver units, symmetrized and clipped to positive semidefinite),
      /// for the semi-implicit force (front/semi_implicit_membrane.h), on
      /// the markers that carry its force with their weights
      /// (add_forces()). With a load radius the spring acts on the patch's
      /// weighted mean, where the force acts at the base: K stays
      /// symmetric, and the patch moves as one with the base.
      void
      add_springs(const Membrane                       &membrane,
                  std::vector<front::PointSpring<dim>> &springs) const;

      /// The largest eigenvalue of a bonded cluster's stiffness (solver
      /// units; per unit depth in 2D), 0 without bonds.
      double
      stiffest(const Membrane &membrane) const;

      MicrovilliSummary
      summary(const Membrane &membrane) const;

      /// Number of microvilli.
      unsigned int
      size() const
      {
        return microvilli.size();
      }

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
           force_unit);
      }

    private:
      struct Microvillus
      {
        MembranePoint<dim> site;
        bool               bonded = false;
        dealii::Point<dim> anchor;       ///< on the wall [m]
        double             density = 0.; ///< N_b [1/m^2]

        template <class Archive>
        void
        serialize(Archive &ar)
        {
          if constexpr (dim == 2)
            ar(site.segment, site.fraction);
          else
            ar(site.triangle,
               site.weights[0],
               site.weights[1],
               site.weights[2]);
          ar(bonded, anchor, density);
        }
      };

      /// The markers that carry a bonded cluster's force, with their
      /// weights (summing to one): see add_forces(). `vertex_areas`: a
      /// cache, empty at first, for the load patches.
      std::vector<std::pair<unsigned int, double>>
      load_weights(const Membrane      &membrane,
                   const Microvillus   &m,
                   std::vector<double> &vertex_areas) const;
      /// The base of a microvillus on the membrane, in metres.
      dealii::Point<dim>
      base(const Membrane &membrane, const Microvillus &m) const;
      /// The membrane's outward unit normal at a microvillus.
      dealii::Tensor<1, dim>
      outward_normal(const Membrane &membrane, const Microvillus &m) const;
      /// The stiffness -d(force)/d(base) of a bonded cluster at base b [m]
      /// (solver units), symmetrized, negative eigenvalues clipped.
      dealii::Tensor<2, dim>
      cluster_stiffness(const dealii::Point<dim> &b,
                        const Microvillus        &m) const;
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
      /// Newtons per solver force: in 2D per unit depth, i.e. times the
      /// depth spacing.
      double force_unit;
      /// 3D: the load radius in solver units (0: point forces).
      double load_radius = 0.;
    };
  } // namespace adhesion
} // namespace cellfront
