#include <cellfront/front/surface_bending.h>

#include <deal.II/base/exceptions.h>

#include <cmath>
#include <map>
#include <utility>

namespace cellfront
{
  namespace front
  {
    using namespace dealii;

    namespace
    {
      /// The hinge's geometry: unit normals of (a, b, c) and (b, a, d), the
      /// unit edge, the heights of c and d over the edge and their
      /// projections on it (0 at a, 1 at b).
      struct HingeGeometry
      {
        Tensor<1, 3> n1, n2, edge;
        double       h_c, h_d, t_c, t_d;

        double
        angle() const
        {
          return std::atan2(cross_product_3d(n1, n2) * edge, n1 * n2);
        }
      };

      HingeGeometry
      geometry(const std::vector<Point<3>> &x, const std::array<unsigned, 4> &v)
      {
        const Point<3> &a = x[v[0]], &b = x[v[1]], &c = x[v[2]], &d = x[v[3]];
        const Tensor<1, 3> e  = b - a;
        const double       e2 = e.norm_square();
        const Tensor<1, 3> N1 = cross_product_3d(e, c - a);
        const Tensor<1, 3> N2 = cross_product_3d(-e, d - b);
        const double       A1 = N1.norm(), A2 = N2.norm();
        AssertThrow(A1 > 0 && A2 > 0 && e2 > 0,
                    ExcMessage("SurfaceBending: a degenerate triangle (zero "
                               "area) at a hinge."));
        const double length = std::sqrt(e2);
        return {N1 / A1,
                N2 / A2,
                e / length,
                A1 / length,
                A2 / length,
                ((c - a) * e) / e2,
                ((d - a) * e) / e2};
      }
    } // namespace



    SurfaceBending::SurfaceBending(const TriangulatedSurface &reference,
                                   const double               kappa)
      : kappa(kappa)
      // k_e = 4 kappa / sqrt(3): the near-equilateral continuum limit.
      , edge_constant(4. * kappa / std::sqrt(3.))
    {
      AssertThrow(kappa >= 0, ExcMessage("SurfaceBending: kappa < 0."));
      // Every directed edge (a, b) of a triangle, with its opposite vertex;
      // its twin (b, a) belongs to the neighbour on a closed oriented
      // surface.
      std::map<std::pair<unsigned int, unsigned int>, unsigned int> opposite;
      for (const auto &t : reference.connectivity())
        for (unsigned int k = 0; k < 3; ++k)
          opposite[{t[k], t[(k + 1) % 3]}] = t[(k + 2) % 3];
      for (const auto &[edge, c] : opposite)
        {
          if (edge.first > edge.second)
            continue;
          const auto twin = opposite.find({edge.second, edge.first});
          AssertThrow(twin != opposite.end(),
                      ExcMessage("SurfaceBending: the surface is not closed "
                                 "and consistently oriented (edge "
                                 + std::to_string(edge.first) + "-"
                                 + std::to_string(edge.second)
                                 + " has one triangle)."));
          Hinge hinge{{{edge.first, edge.second, c, twin->second}}, 0.};
          hinge.reference_angle
            = geometry(reference.positions(), hinge.v).angle();
          hinges.push_back(hinge);
        }
    }



    void
    SurfaceBending::add_forces(const TriangulatedSurface &surface,
                               std::vector<Tensor<1, 3>> &forces,
                               const WorkShare           &share) const
    {
      const auto &x = surface.positions();
      if (forces.empty())
        forces.resize(x.size());
      AssertDimension(forces.size(), x.size());
      const auto [first, last] = share.range(hinges.size());
      for (unsigned int i = first; i < last; ++i)
        {
          const Hinge        &hinge = hinges[i];
          const HingeGeometry g     = geometry(x, hinge.v);
          const double        dE_dtheta
            = edge_constant * std::sin(g.angle() - hinge.reference_angle);
          const Tensor<1, 3> grad_c = -g.n1 / g.h_c, grad_d = -g.n2 / g.h_d;
          const Tensor<1, 3> grad_a
            = -(1. - g.t_c) * grad_c - (1. - g.t_d) * grad_d;
          const Tensor<1, 3> grad_b = -g.t_c * grad_c - g.t_d * grad_d;
          forces[hinge.v[0]] -= dE_dtheta * grad_a;
          forces[hinge.v[1]] -= dE_dtheta * grad_b;
          forces[hinge.v[2]] -= dE_dtheta * grad_c;
          forces[hinge.v[3]] -= dE_dtheta * grad_d;
        }
    }



    double
    SurfaceBending::energy(const TriangulatedSurface &surface) const
    {
      double E = 0.;
      for (const auto &hinge : hinges)
        E += 1.
             - std::cos(geometry(surface.positions(), hinge.v).angle()
                        - hinge.reference_angle);
      return edge_constant * E;
    }



    std::vector<double>
    SurfaceBending::angles(const TriangulatedSurface &surface) const
    {
      std::vector<double> theta;
      theta.reserve(hinges.size());
      for (const auto &hinge : hinges)
        theta.push_back(geometry(surface.positions(), hinge.v).angle());
      return theta;
    }
  } // namespace front
} // namespace cellfront
