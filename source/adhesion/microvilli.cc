#include <cellfront/adhesion/ligand_wall.h>
#include <cellfront/adhesion/microvilli.h>
#include <cellfront/core/units.h>
#include <cellfront/front/front.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/symmetric_tensor.h>

#include <cmath>
#include <limits>

namespace cellfront
{
  namespace adhesion
  {
    using namespace dealii;

    AdhesionParameters::AdhesionParameters()
      : ParameterAcceptor("/adhesion")
    {
      add_parameter("ligand wall",
                    ligand_wall,
                    "none: no adhesion (nothing of it is computed). bottom: "
                    "the wall y = 0 carries ligands; top: the wall y = Hc. "
                    "Microvilli on every cell membrane bond to it.",
                    this->prm,
                    Patterns::Selection(ligand_wall_names()));
      add_parameter("number of microvilli",
                    n_microvilli,
                    "N_mv per cell, at equal arc spacing on the reference "
                    "membrane; at most 1e5.",
                    this->prm,
                    Patterns::Integer(1, 100000));
      add_parameter("depth spacing",
                    depth_spacing_um,
                    "Spacing of microvilli in the depth direction [um]: a 2D "
                    "force per unit depth is a microvillus's force divided by "
                    "it. 0: the arc spacing.",
                    this->prm,
                    Patterns::Double(0));
      add_parameter("spring form",
                    spring_form,
                    "paper: bond length of eq. (16) with k_b. balanced: with "
                    "n_b k_b, so that microvillus and bond cluster balance.",
                    this->prm,
                    Patterns::Selection("paper|balanced"));
      add_parameter("ligand density",
                    ligand_density,
                    "N_l [1/um^2].",
                    this->prm,
                    Patterns::Double(0));
      add_parameter("receptor density",
                    receptor_density,
                    "N_r [1/um^2].",
                    this->prm,
                    Patterns::Double(0));
      add_parameter("forward rate",
                    forward_rate,
                    "k_f0 [m^2/s].",
                    this->prm,
                    Patterns::Double(0));
      add_parameter("reverse rate",
                    reverse_rate,
                    "k_r0 [1/s].",
                    this->prm,
                    Patterns::Double(0));
      add_parameter("bond stiffness",
                    bond_stiffness,
                    "k_b [pN/um].",
                    this->prm,
                    Patterns::Double(1e-300));
      add_parameter("transition stiffness",
                    transition_stiffness,
                    "k_ts [pN/um].",
                    this->prm,
                    Patterns::Double(0));
      add_parameter("microvillus stiffness",
                    microvillus_stiffness,
                    "k_mv [pN/um].",
                    this->prm,
                    Patterns::Double(1e-300));
      add_parameter("microvillus radius",
                    microvillus_radius,
                    "r_mv [um].",
                    this->prm,
                    Patterns::Double(1e-300));
      add_parameter("microvillus length",
                    microvillus_length,
                    "l_mv0 [um].",
                    this->prm,
                    Patterns::Double(0));
      add_parameter("bond length",
                    bond_length,
                    "l_b0 [um].",
                    this->prm,
                    Patterns::Double(0));
      add_parameter("formation tolerance",
                    formation_tolerance,
                    "A free microvillus bonds when its tip is within (1 + "
                    "this) l_b0 of the wall; 0: within l_b0, as the paper "
                    "states (a calibration parameter, doc/detachment.md).",
                    this->prm,
                    Patterns::Double(0, 10));
      add_parameter("boltzmann constant",
                    boltzmann,
                    "k_B [J/K] (Table 1: 1.4e-23).",
                    this->prm,
                    Patterns::Double(1e-300));
      add_parameter("temperature",
                    temperature,
                    "T [K].",
                    this->prm,
                    Patterns::Double(1e-300));
    }



    BondParameters
    AdhesionParameters::bond_parameters() const
    {
      BondParameters b;
      b.ligand_density        = ligand_density * 1e12;
      b.receptor_density      = receptor_density * 1e12;
      b.forward_rate          = forward_rate;
      b.reverse_rate          = reverse_rate;
      b.bond_stiffness        = bond_stiffness * 1e-6; // pN/um = 1e-6 N/m
      b.transition_stiffness  = transition_stiffness * 1e-6;
      b.microvillus_stiffness = microvillus_stiffness * 1e-6;
      b.microvillus_radius    = microvillus_radius * 1e-6;
      b.microvillus_length    = microvillus_length * 1e-6;
      b.bond_length           = bond_length * 1e-6;
      b.formation_tolerance   = formation_tolerance;
      b.thermal_energy        = boltzmann * temperature;
      b.balanced              = spring_form == "balanced";
      return b;
    }



    template <int dim>
    Microvilli<dim>::Microvilli(const front::Front<dim> &membrane,
                                const unsigned int       n,
                                const double             depth_spacing_m,
                                const BondKinetics      &kinetics,
                                const LigandWall<dim>   &wall,
                                const Units             &units)
      : kinetics(kinetics)
      , wall(wall)
      , units(units)
    {
      // The scene rejects adhesion in dimensionless scenes before any work.
      Assert(units.physical(),
             ExcMessage("Microvilli need physical units (rates in 1/s)."));
      // Equal reference arc spacing; the first microvillus half a spacing
      // after marker 0.
      double perimeter = 0;
      for (unsigned int k = 0; k < membrane.n_markers(); ++k)
        perimeter += membrane.reference_length(k);
      const double spacing = perimeter / n;
      depth_spacing
        = depth_spacing_m > 0 ? depth_spacing_m : spacing * metres();
      unsigned int k  = 0;
      double       s0 = 0; // arc length at the start of segment k
      for (unsigned int j = 0; j < n; ++j)
        {
          const double s = (j + 0.5) * spacing;
          while (s > s0 + membrane.reference_length(k))
            s0 += membrane.reference_length(k++);
          microvilli.push_back(
            Microvillus{k, (s - s0) / membrane.reference_length(k)});
        }
      form_bonds(membrane);
      n_formed = 0; // count only those formed after the start
    }



    template <int dim>
    Point<dim>
    Microvilli<dim>::base(const front::Front<dim> &membrane,
                          const Microvillus       &m) const
    {
      return (membrane.positions()[m.segment]
              + m.fraction * membrane.segment(m.segment))
             * metres();
    }



    template <int dim>
    double
    Microvilli<dim>::bond_length(const Point<dim>  &b,
                                 const Microvillus &m) const
    {
      const double l_x = b.distance(wall.anchor(m.anchor));
      return kinetics.bond_length(l_x, kinetics.bonds(m.density));
    }



    template <int dim>
    Tensor<1, dim>
    Microvilli<dim>::cluster_force(const Point<dim>  &b,
                                   const Microvillus &m) const
    {
      const Tensor<1, dim> to_anchor = wall.anchor(m.anchor) - b;
      const double         l_x       = to_anchor.norm();
      if (l_x == 0.)
        return {};
      return kinetics.force(kinetics.bonds(m.density), bond_length(b, m))
             * to_anchor / l_x;
    }



    template <int dim>
    void
    Microvilli<dim>::form_bonds(const front::Front<dim> &membrane)
    {
      const auto &p = kinetics.parameters();
      for (auto &m : microvilli)
        if (!m.bonded)
          {
            const Point<dim>     b = base(membrane, m);
            const Tensor<1, dim> s = membrane.segment(m.segment);
            // The tip, l_mv0 along the outward normal of the
            // counter-clockwise front, (s_y, -s_x) / |s|.
            const Tensor<1, dim> outward({s[1] / s.norm(), -s[0] / s.norm()});
            const double         tip_height
              = wall.height(b + p.microvillus_length * outward);
            if (tip_height
                > p.bond_length * (1. + p.formation_tolerance) * (1. + 1e-9))
              continue;
            m.anchor = wall.coordinate(b);
            // Equilibrium at the bond length (balanced form: a few fixed-point
            // passes, as l_b depends on n_b).
            m.density = kinetics.equilibrium(p.bond_length);
            for (unsigned int i = 0; i < 4; ++i)
              m.density = kinetics.equilibrium(bond_length(b, m));
            m.bonded = kinetics.bonds(m.density) >= 1.;
            n_formed += m.bonded;
          }
    }



    template <int dim>
    void
    Microvilli<dim>::advance(const front::Front<dim> &membrane, const double dt)
    {
      std::vector<double> broken_at; // base x of the clusters broken now
      double rearmost_survivor = std::numeric_limits<double>::infinity();
      for (auto &m : microvilli)
        if (m.bonded)
          {
            const Point<dim> b = base(membrane, m);
            kinetics.advance(m.density,
                             bond_length(b, m),
                             dt * units.time_scale);
            if (kinetics.bonds(m.density) < 1.)
              {
                m.bonded  = false;
                m.density = 0.;
                broken_at.push_back(wall.coordinate(b));
              }
            else
              rearmost_survivor
                = std::min(rearmost_survivor, wall.coordinate(b));
          }
      for (const double x : broken_at)
        {
          const bool trailing = x <= rearmost_survivor;
          if (n_ruptures == 0)
            first_rupture_trailing = trailing;
          ++n_ruptures;
          n_trailing_ruptures += trailing;
        }
      form_bonds(membrane);
    }



    template <int dim>
    void
    Microvilli<dim>::add_forces(const front::Front<dim> &membrane,
                                Tensor<1, dim>          *forces) const
    {
      const unsigned int n_markers = membrane.n_markers();
      for (const auto &m : microvilli)
        if (m.bonded)
          {
            // Per unit depth, in solver units.
            const Tensor<1, dim> f = cluster_force(base(membrane, m), m)
                                     / (depth_spacing * units.stress_scale
                                        * units.length_scale * 1e-6);
            forces[m.segment] += (1. - m.fraction) * f;
            forces[(m.segment + 1) % n_markers] += m.fraction * f;
          }
    }



    template <int dim>
    void
    Microvilli<dim>::add_springs(
      const front::Front<dim>              &membrane,
      std::vector<front::PointSpring<dim>> &springs) const
    {
      const unsigned int n_markers = membrane.n_markers();
      const double       per_depth
        = 1. / (depth_spacing * units.stress_scale * units.length_scale * 1e-6);
      for (const auto &m : microvilli)
        if (m.bonded)
          {
            // b in metres; central differences a small fraction of the
            // bond length (the force is smooth away from the anchor).
            const Point<dim> b   = base(membrane, m);
            const double     eps = 1e-4
                               * std::max((wall.anchor(m.anchor) - b).norm(),
                                          kinetics.parameters().bond_length);
            Tensor<2, dim> k;
            for (unsigned int d = 0; d < dim; ++d)
              {
                Point<dim> plus = b, minus = b;
                plus[d] += eps;
                minus[d] -= eps;
                const Tensor<1, dim> df
                  = cluster_force(plus, m) - cluster_force(minus, m);
                // Per unit depth and per solver length.
                for (unsigned int e = 0; e < dim; ++e)
                  k[e][d] = -per_depth * metres() * df[e] / (2. * eps);
              }
            // Symmetric part, negative eigenvalues clipped.
            const auto eig
              = eigenvectors(SymmetricTensor<2, dim>(0.5 * (k + transpose(k))));
            Tensor<2, dim> psd;
            for (const auto &[value, vector] : eig)
              if (value > 0)
                psd += value * outer_product(vector, vector);
            springs.push_back({m.segment,
                               (m.segment + 1) % n_markers,
                               1. - m.fraction,
                               m.fraction,
                               psd});
          }
    }



    template <int dim>
    MicrovilliSummary
    Microvilli<dim>::summary(const front::Front<dim> &membrane) const
    {
      MicrovilliSummary s{0,
                          0.,
                          std::numeric_limits<double>::quiet_NaN(),
                          std::numeric_limits<double>::quiet_NaN(),
                          0.,
                          n_ruptures,
                          n_trailing_ruptures,
                          n_formed,
                          first_rupture_trailing};
      for (const auto &m : microvilli)
        if (m.bonded)
          {
            const Point<dim> b = base(membrane, m);
            ++s.bonded;
            s.bonds += kinetics.bonds(m.density);
            const double x  = wall.coordinate(b) / metres();
            s.trailing_edge = s.bonded == 1 ? x : std::min(s.trailing_edge, x);
            s.leading_edge  = s.bonded == 1 ? x : std::max(s.leading_edge, x);
            s.max_force     = std::max(s.max_force, cluster_force(b, m).norm());
          }
      return s;
    }

    template class Microvilli<2>;
  } // namespace adhesion
} // namespace cellfront
