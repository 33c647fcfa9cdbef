#include <cellfront/adhesion/ligand_wall.h>
#include <cellfront/adhesion/microvilli.h>
#include <cellfront/core/units.h>
#include <cellfront/front/front.h>

#include <deal.II/base/exceptions.h>
#include <deal.II/base/symmetric_tensor.h>

#include <algorithm>
#include <array>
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
                    "none: no adhesion (nothing of it is computed). "
                      + ligand_walls<2>().help()
                      + " Microvilli on every cell membrane bond to it.",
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
                    "2D: spacing of microvilli in the depth direction [um]: a "
                    "2D force per unit depth is a microvillus's force divided "
                    "by it. 0: the arc spacing. 3D has no depth: it must be "
                    "0 there.",
                    this->prm,
                    Patterns::Double(0));
      add_parameter("microvillus density",
                    microvillus_density,
                    "3D: microvilli per membrane area [1/um^2], spread evenly "
                    "over the reference membrane; 0: 'number of microvilli' "
                    "per cell. The 2D default's (100 on 2 pi R at depth "
                    "spacing 11 um, R = 6.5 um) is 0.223, i.e. 118 on that "
                    "sphere. 2D: must be 0.",
                    this->prm,
                    Patterns::Double(0, 100));
      add_parameter("microvillus lattice rotation",
                    lattice_rotation_deg,
                    "Another placement of the microvilli at the same "
                    "density, for the spread of a result over placements "
                    "(benchmarks/ensemble.py). 3D: turn the microvilli's "
                    "lattice (the spherical Fibonacci lattice from the "
                    "centroid) about the floor's normal through the centroid "
                    "by this angle [deg]. 2D: move the rows along the "
                    "reference membrane by this angle's share of its "
                    "perimeter (on a circle, the same turn); placements "
                    "repeat every 360 / N_mv deg.",
                    this->prm,
                    Patterns::Double(-360, 360));
      add_parameter("microvillus load radius",
                    load_radius_um,
                    "3D: a bonded microvillus passes its force to the "
                    "membrane within this distance of its base [um], "
                    "weighted (1 - r^2/a^2)^2 by vertex area, as its root "
                    "spreads the load into the cortex; 0: a point force on "
                    "its triangle. The area each microvillus owns at 0.223 "
                    "per um^2 has the radius 1.19 um. 2D: must be 0.",
                    this->prm,
                    Patterns::Double(0, 100));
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
    Microvilli<dim>::Microvilli(const Membrane        &membrane,
                                const unsigned int     n,
                                const double           depth_spacing_m,
                                const BondKinetics    &kinetics,
                                const LigandWall<dim> &wall,
                                const Units           &units,
                                const double           load_radius_m,
                                const double           lattice_rotation)
      : kinetics(kinetics)
      , wall(wall)
      , units(units)
      , load_radius(load_radius_m / metres())
    {
      // The scene rejects adhesion in dimensionless scenes before any work.
      Assert(units.physical(),
             ExcMessage("Microvilli need physical units (rates in 1/s)."));
      if constexpr (dim == 2)
        {
          // Equal reference arc spacing; the first microvillus half a
          // spacing after marker 0, moved on by the rotation's share of the
          // perimeter.
          double perimeter = 0;
          for (unsigned int k = 0; k < membrane.n_markers(); ++k)
            perimeter += membrane.reference_length(k);
          const double spacing = perimeter / n;
          const double depth
            = depth_spacing_m > 0 ? depth_spacing_m : spacing * metres();
          force_unit = depth * units.stress_scale * units.length_scale * 1e-6;
          // In [0, perimeter): the shift taken modulo the perimeter first.
          const double shift = perimeter
                               * (lattice_rotation / (2 * M_PI)
                                  - std::floor(lattice_rotation / (2 * M_PI)));
          for (unsigned int j = 0; j < n; ++j)
            {
              double s = (j + 0.5) * spacing + shift;
              if (s >= perimeter)
                s -= perimeter;
              unsigned int k  = 0;
              double       s0 = 0; // arc length at the start of segment k
              while (k + 1 < membrane.n_markers()
                     && s > s0 + membrane.reference_length(k))
                s0 += membrane.reference_length(k++);
              Microvillus mv;
              mv.site = ArcPoint{k, (s - s0) / membrane.reference_length(k)};
              microvilli.push_back(mv);
            }
        }
      else
        {
          (void)depth_spacing_m;
          force_unit = units.stress_scale * metres() * metres();
          for (const auto &site :
               front::evenly_spread_points(membrane, n, lattice_rotation))
            {
              Microvillus mv;
              mv.site = site;
              microvilli.push_back(mv);
            }
        }
      form_bonds(membrane);
      n_formed = 0; // count only those formed after the start
    }



    template <int dim>
    Point<dim>
    Microvilli<dim>::base(const Membrane &membrane, const Microvillus &m) const
    {
      if constexpr (dim == 2)
        return (membrane.positions()[m.site.segment]
                + m.site.fraction * membrane.segment(m.site.segment))
               * metres();
      else
        return front::position(membrane, m.site) * metres();
    }



    template <int dim>
    Tensor<1, dim>
    Microvilli<dim>::outward_normal(const Membrane    &membrane,
                                    const Microvillus &m) const
    {
      if constexpr (dim == 2)
        {
          // (s_y, -s_x) / |s| of the counter-clockwise front.
          const Tensor<1, dim> s = membrane.segment(m.site.segment);
          return Tensor<1, dim>({s[1] / s.norm(), -s[0] / s.norm()});
        }
      else
        {
          const Tensor<1, dim> n = membrane.area_normal(m.site.triangle);
          return n / n.norm();
        }
    }



    template <int dim>
    double
    Microvilli<dim>::bond_length(const Point<dim>  &b,
                                 const Microvillus &m) const
    {
      return kinetics.bond_length(b.distance(m.anchor),
                                  kinetics.bonds(m.density));
    }



    template <int dim>
    Tensor<1, dim>
    Microvilli<dim>::cluster_force(const Point<dim>  &b,
                                   const Microvillus &m) const
    {
      const Tensor<1, dim> to_anchor = m.anchor - b;
      const double         l_x       = to_anchor.norm();
      if (l_x == 0.)
        return {};
      return kinetics.force(kinetics.bonds(m.density), bond_length(b, m))
             * to_anchor / l_x;
    }



    template <int dim>
    void
    Microvilli<dim>::form_bonds(const Membrane &membrane)
    {
      const auto &p = kinetics.parameters();
      for (auto &m : microvilli)
        if (!m.bonded)
          {
            const Point<dim> b          = base(membrane, m);
            const double     tip_height = wall.height(
              b + p.microvillus_length * outward_normal(membrane, m));
            if (tip_height
                > p.bond_length * (1. + p.formation_tolerance) * (1. + 1e-9))
              continue;
            m.anchor = wall.project(b);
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
    Microvilli<dim>::advance(const Membrane &membrane, const double dt)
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
    std::vector<std::pair<unsigned int, double>>
    Microvilli<dim>::load_weights(const Membrane      &membrane,
                                  const Microvillus   &m,
                                  std::vector<double> &vertex_areas) const
    {
      if constexpr (dim == 2)
        {
          (void)vertex_areas;
          return {{m.site.segment, 1. - m.site.fraction},
                  {(m.site.segment + 1) % membrane.n_markers(),
                   m.site.fraction}};
        }
      else
        {
          const auto &triangle = membrane.connectivity()[m.site.triangle];
          std::vector<std::pair<unsigned int, double>> on_triangle;
          for (unsigned int k = 0; k < 3; ++k)
            on_triangle.emplace_back(triangle[k], m.site.weights[k]);
          if (load_radius == 0.)
            return on_triangle;
          if (vertex_areas.empty())
            {
              vertex_areas.assign(membrane.n_vertices(), 0.);
              for (unsigned int t = 0; t < membrane.n_triangles(); ++t)
                for (const unsigned int v : membrane.connectivity()[t])
                  vertex_areas[v] += membrane.area_normal(t).norm() / 3.;
            }
          const Point<dim> b   = front::position(membrane, m.site);
          const auto      &x   = membrane.positions();
          double           sum = 0;
          std::vector<std::pair<unsigned int, double>> patch;
          for (unsigned int v = 0; v < x.size(); ++v)
            {
              const double q
                = x[v].distance_square(b) / (load_radius * load_radius);
              if (q < 1.)
                {
                  const double w = vertex_areas[v] * (1. - q) * (1. - q);
                  if (w > 0)
                    {
                      patch.emplace_back(v, w);
                      sum += w;
                    }
                }
            }
          if (sum == 0.) // no vertex within the radius
            return on_triangle;
          for (auto &[v, w] : patch)
            w /= sum;
          return patch;
        }
    }



    template <int dim>
    void
    Microvilli<dim>::add_forces(const Membrane &membrane,
                                Tensor<1, dim> *forces) const
    {
      std::vector<double> vertex_areas; // with a load radius
      for (const auto &m : microvilli)
        if (m.bonded)
          {
            const Tensor<1, dim> f
              = cluster_force(base(membrane, m), m) / force_unit;
            for (const auto &[v, w] : load_weights(membrane, m, vertex_areas))
              forces[v] += w * f;
          }
    }



    template <int dim>
    Tensor<2, dim>
    Microvilli<dim>::cluster_stiffness(const Point<dim>  &b,
                                       const Microvillus &m) const
    {
      // b in metres; central differences a small fraction of the bond
      // length (the force is smooth away from the anchor).
      const double eps
        = 1e-4
          * std::max((m.anchor - b).norm(), kinetics.parameters().bond_length);
      Tensor<2, dim> k;
      for (unsigned int d = 0; d < dim; ++d)
        {
          Point<dim> plus = b, minus = b;
          plus[d] += eps;
          minus[d] -= eps;
          const Tensor<1, dim> df
            = cluster_force(plus, m) - cluster_force(minus, m);
          // In solver forces (per unit depth in 2D) per solver length.
          for (unsigned int e = 0; e < dim; ++e)
            k[e][d] = -metres() / force_unit * df[e] / (2. * eps);
        }
      // Symmetric part, negative eigenvalues clipped.
      const auto eig
        = eigenvectors(SymmetricTensor<2, dim>(0.5 * (k + transpose(k))));
      Tensor<2, dim> psd;
      for (const auto &[value, vector] : eig)
        if (value > 0)
          psd += value * outer_product(vector, vector);
      return psd;
    }



    template <int dim>
    void
    Microvilli<dim>::add_springs(
      const Membrane                       &membrane,
      std::vector<front::PointSpring<dim>> &springs) const
    {
      std::vector<double> vertex_areas; // with a load radius
      for (const auto &m : microvilli)
        if (m.bonded)
          springs.push_back({load_weights(membrane, m, vertex_areas),
                             cluster_stiffness(base(membrane, m), m)});
    }



    template <int dim>
    double
    Microvilli<dim>::stiffest(const Membrane &membrane) const
    {
      double k = 0;
      for (const auto &m : microvilli)
        if (m.bonded)
          k = std::max(k,
                       eigenvalues(SymmetricTensor<2, dim>(
                         cluster_stiffness(base(membrane, m), m)))[0]);
      return k;
    }



    namespace
    {
      /// Area of the convex hull of points in a plane (Andrew's monotone
      /// chain).
      double
      convex_hull_area(std::vector<std::array<double, 2>> p)
      {
        if (p.size() < 3)
          return 0.;
        std::sort(p.begin(), p.end());
        const auto cross = [](const auto &o, const auto &a, const auto &b) {
          return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0]);
        };
        std::vector<std::array<double, 2>> hull(2 * p.size());
        std::size_t                        k = 0;
        for (std::size_t i = 0; i < p.size(); ++i)
          {
            while (k >= 2 && cross(hull[k - 2], hull[k - 1], p[i]) <= 0)
              --k;
            hull[k++] = p[i];
          }
        for (std::size_t i = p.size() - 1, t = k + 1; i > 0; --i)
          {
            while (k >= t && cross(hull[k - 2], hull[k - 1], p[i - 1]) <= 0)
              --k;
            hull[k++] = p[i - 1];
          }
        double area = 0;
        for (std::size_t i = 0; i + 1 < k; ++i)
          area += hull[i][0] * hull[i + 1][1] - hull[i + 1][0] * hull[i][1];
        return 0.5 * std::abs(area);
      }
    } // namespace



    template <int dim>
    MicrovilliSummary
    Microvilli<dim>::summary(const Membrane &membrane) const
    {
      const double      nan = std::numeric_limits<double>::quiet_NaN();
      MicrovilliSummary s{0,
                          0.,
                          nan,
                          nan,
                          nan,
                          nan,
                          0.,
                          0.,
                          0.,
                          n_ruptures,
                          n_trailing_ruptures,
                          n_formed,
                          first_rupture_trailing};
      std::vector<std::array<double, 2>> footprint;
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
            if constexpr (dim == 3)
              {
                const Point<dim> w = wall.project(b) / metres();
                s.near_side
                  = s.bonded == 1 ? w[2] : std::min(s.near_side, w[2]);
                s.far_side = s.bonded == 1 ? w[2] : std::max(s.far_side, w[2]);
                footprint.push_back({{w[0], w[2]}});
              }
          }
      if constexpr (dim == 2)
        s.footprint = s.bonded > 0 ? s.leading_edge - s.trailing_edge : 0.;
      else
        s.footprint = convex_hull_area(footprint);

      // The membrane within reach of the wall: the pieces (segments,
      // triangles) whose every marker is.
      const auto  &p = kinetics.parameters();
      const double reach
        = (p.microvillus_length + p.bond_length * (1. + p.formation_tolerance))
          * (1. + 1e-9);
      const auto near = [&](const Point<dim> &x) {
        return wall.height(x * metres()) <= reach;
      };
      const auto &x = membrane.positions();
      if constexpr (dim == 2)
        {
          for (unsigned int k = 0; k < x.size(); ++k)
            if (near(x[k]) && near(x[(k + 1) % x.size()]))
              s.contact += x[k].distance(x[(k + 1) % x.size()]);
        }
      else
        for (unsigned int t = 0; t < membrane.n_triangles(); ++t)
          {
            const auto &v = membrane.connectivity()[t];
            if (near(x[v[0]]) && near(x[v[1]]) && near(x[v[2]]))
              s.contact += membrane.area_normal(t).norm();
          }
      return s;
    }

    template class Microvilli<2>;
    template class Microvilli<3>;
  } // namespace adhesion
} // namespace cellfront
