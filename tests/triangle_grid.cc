// front::TriangleGrid against brute force by other methods: on a sphere, on
// a wavy, non-convex star-shaped surface (an icosphere of 2562 vertices
// with radius 1 + 0.25 sin(3 theta) cos(2 phi)) and on a tetrahedron (with
// points by its sharp edges and corners),
// - the sign must agree everywhere with the generalized winding number
//   (the solid angle of all triangles, Van Oosterom & Strackee 1983: 4 pi
//   inside, 0 outside), for 20000 random points and for the points whose
//   rays along +x run exactly through a vertex (x shifted off the vertex,
//   y and z equal to it, and the mesh-like points on a lattice through the
//   sphere's poles): a ray test that is not watertight miscounts them;
// - the distance must be the same as the minimum over all triangles of the
//   distance computed by projection onto the plane and the three edges
//   (to round-off) wherever it is within reach, and beyond reach the grid
//   must say so, for bins smaller and larger than the reach;
// - the queries of a mesh cell's points with one QueryHint
//   (restrict_hint(), the last nearest triangle, shared rays) must give the
//   distances within reach and the signs of the queries without it, bit for
//   bit.
#include <cellfront/front/triangle_grid.h>
#include <cellfront/front/triangulated_surface.h>

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include "tests.h"

using namespace dealii;
using namespace cellfront;

namespace
{
  double
  segment_distance(const Point<3> &p, const Point<3> &a, const Point<3> &b)
  {
    const Tensor<1, 3> s = b - a;
    const double       t = std::clamp(((p - a) * s) / (s * s), 0., 1.);
    return p.distance(a + t * s);
  }

  /// Distance to a triangle: to its plane where the foot lies inside
  /// (barycentric coordinates from sub-areas), else to the nearest edge.
  double
  triangle_distance(const Point<3> &p,
                    const Point<3> &a,
                    const Point<3> &b,
                    const Point<3> &c)
  {
    const Tensor<1, 3> n  = cross_product_3d(b - a, c - a);
    const double       nn = n * n;
    const Point<3>     f  = p - ((p - a) * n / nn) * n;
    const double       wa = cross_product_3d(b - f, c - f) * n / nn,
                 wb       = cross_product_3d(c - f, a - f) * n / nn,
                 wc       = cross_product_3d(a - f, b - f) * n / nn;
    if (wa >= 0 && wb >= 0 && wc >= 0)
      return p.distance(f);
    return std::min({segment_distance(p, a, b),
                     segment_distance(p, b, c),
                     segment_distance(p, c, a)});
  }

  /// Solid angle of all triangles seen from p over 4 pi.
  double
  winding_number(const front::TriangulatedSurface &s, const Point<3> &p)
  {
    double w = 0;
    for (const auto &t : s.connectivity())
      {
        const Tensor<1, 3> a = s.positions()[t[0]] - p,
                           b = s.positions()[t[1]] - p,
                           c = s.positions()[t[2]] - p;
        const double la = a.norm(), lb = b.norm(), lc = c.norm();
        w += 2.
             * std::atan2(a * cross_product_3d(b, c),
                          la * lb * lc + (a * b) * lc + (b * c) * la
                            + (c * a) * lb);
      }
    return w / (4. * M_PI);
  }

  double
  brute_distance(const front::TriangulatedSurface &s, const Point<3> &p)
  {
    double d = std::numeric_limits<double>::max();
    for (const auto &t : s.connectivity())
      d = std::min(d,
                   triangle_distance(p,
                                     s.positions()[t[0]],
                                     s.positions()[t[1]],
                                     s.positions()[t[2]]));
    return d;
  }
} // namespace

int
main()
{
  const Point<3> center(0.3, -0.2, 0.1);
  const auto     sphere = front::icosphere(center, 1., 4);
  auto           wavy   = sphere;
  {
    auto x = wavy.positions();
    for (auto &v : x)
      {
        const Tensor<1, 3> r     = v - center;
        const double       theta = std::acos(std::clamp(r[2], -1., 1.)),
                     phi         = std::atan2(r[1], r[0]);
        v                        = center
            + (1. + 0.25 * std::sin(3. * theta) * std::cos(2. * phi)) * r;
      }
    wavy.set_positions(x);
  }

  // A tetrahedron, a corner at the centre: across its edges the faces'
  // normals turn by up to 125 degrees, so that near an edge or a corner one
  // face's normal can give the wrong sign and only the pseudo-normals (the
  // edge's, the corner's) give the right one.
  const front::TriangulatedSurface tetrahedron(
    {center,
     center + Point<3>(1., 0., 0.),
     center + Point<3>(0., 1., 0.),
     center + Point<3>(0., 0., 1.)},
    {{{0, 2, 1}}, {{0, 1, 3}}, {{0, 3, 2}}, {{1, 2, 3}}});

  bool ok = true;
  const std::vector<std::pair<std::string, const front::TriangulatedSurface *>>
    surfaces{{"sphere", &sphere},
             {"wavy surface", &wavy},
             {"tetrahedron", &tetrahedron}};
  for (const auto &[name, surface] : surfaces)
    {
      // The points: random ones around the surface, then the degenerate
      // ones (rays through vertices).
      std::vector<Point<3>>                  points;
      std::mt19937                           random(7);
      std::uniform_real_distribution<double> u(-1.6, 1.6);
      for (unsigned int i = 0; i < 20000; ++i)
        points.push_back(center + Point<3>(u(random), u(random), u(random)));
      // By the tetrahedron's edges and corners: 2000 random points within
      // 0.05 of each.
      if (surface == &tetrahedron)
        {
          std::uniform_real_distribution<double> t(0., 1.), w(-0.05, 0.05);
          const auto                            &v = surface->positions();
          for (unsigned int a = 0; a < 4; ++a)
            for (unsigned int b = a; b < 4; ++b)
              for (unsigned int i = 0; i < 2000; ++i)
                points.push_back(
                  v[a] + t(random) * (v[b] - v[a])
                  + Tensor<1, 3>({w(random), w(random), w(random)}));
        }
      const unsigned int n_random = points.size();
      for (const auto &v : surface->positions())
        for (const double dx : {-0.4, 0.3, -2., 2.})
          points.emplace_back(v[0] + dx, v[1], v[2]);
      for (int i = -6; i <= 6; ++i)
        for (int j = -6; j <= 6; ++j)
          for (int k = -6; k <= 6; ++k)
            points.push_back(center + Point<3>(0.25 * i, 0.25 * j, 0.25 * k));

      std::vector<double> distance(points.size());
      std::vector<bool>   inside(points.size());
      unsigned int        n_inside = 0, n_unsure = 0;
      for (unsigned int i = 0; i < points.size(); ++i)
        {
          distance[i]  = brute_distance(*surface, points[i]);
          const auto w = winding_number(*surface, points[i]);
          inside[i]    = w > 0.5;
          n_inside += inside[i];
          // Points on the surface (the lattice hits vertices of the sphere)
          // have no sign to check.
          n_unsure += distance[i] < 1e-12;
        }
      std::cout << name << ": " << points.size() << " points ("
                << points.size() - n_random << " on rays through vertices), "
                << n_inside << " inside, " << n_unsure << " on the surface"
                << std::endl;

      for (const double bin : {0.05, 0.2, 1.})
        for (const double reach : {0., 0.1, 0.5})
          {
            const front::TriangleGrid grid(*surface, bin);
            unsigned int              sign_errors = 0, ray_sign_errors = 0,
                         distance_errors = 0, reach_errors = 0, near = 0;
            for (unsigned int i = 0; i < points.size(); ++i)
              {
                const double d = grid.signed_distance(points[i], reach);
                if (distance[i] >= 1e-12 && (d < 0) != inside[i])
                  ++(i < n_random ? sign_errors : ray_sign_errors);
                // A point at the reach to round-off (the tetrahedron's
                // lattice points lie at 0.5 from its faces) may be counted
                // on either side of it.
                if (std::abs(distance[i] - reach) <= 1e-12)
                  continue;
                if (distance[i] <= reach)
                  {
                    ++near;
                    distance_errors
                      += std::abs(std::abs(d) - distance[i]) > 1e-12;
                  }
                else
                  reach_errors += !(std::abs(d) > reach);
              }
            const std::string what = name + ", bins "
                                     + cellfront_tests::sci(bin, 1) + ", reach "
                                     + cellfront_tests::sci(reach, 1);
            std::cout << what << ": " << near << " points within reach"
                      << std::endl;
            ok &= cellfront_tests::check(what + ": signs agree",
                                         sign_errors == 0);
            ok &= cellfront_tests::check(
              what + ": signs on rays through vertices agree",
              ray_sign_errors == 0);
            ok
              &= cellfront_tests::check(what + ": distances within reach agree",
                                        distance_errors == 0);
            ok
              &= cellfront_tests::check(what + ": beyond reach is beyond reach",
                                        reach_errors == 0);

            // The queries of a mesh cell's 3 x 3 x 3 Gauss points in a row
            // with one QueryHint (restricted to the cell, x fastest, so that
            // three points in a row share a ray) must give the same
            // distances within reach and signs, bit for bit, as the queries
            // without it.
            std::mt19937                           cell_random(11);
            std::uniform_real_distribution<double> c(-1.4, 1.4);
            const double edge = 0.12, offset = 0.5 * edge * std::sqrt(0.6);
            unsigned int n_hinted = 0, n_hinted_near = 0, hint_errors = 0;
            for (unsigned int cell = 0; cell < 400; ++cell)
              {
                const Point<3> centre
                  = center
                    + Point<3>(c(cell_random), c(cell_random), c(cell_random));
                front::TriangleGrid::QueryHint hint;
                grid.restrict_hint(centre,
                                   0.5 * edge * std::sqrt(3.),
                                   reach,
                                   hint);
                for (int k = -1; k <= 1; ++k)
                  for (int j = -1; j <= 1; ++j)
                    for (int i = -1; i <= 1; ++i)
                      {
                        const Point<3> p = centre + offset * Point<3>(i, j, k);
                        const double   plain = grid.signed_distance(p, reach);
                        const double   hinted
                          = grid.signed_distance(p, reach, &hint);
                        ++n_hinted;
                        if (std::abs(plain) <= reach)
                          {
                            ++n_hinted_near;
                            hint_errors += hinted != plain;
                          }
                        else
                          hint_errors += (hinted < 0) != (plain < 0)
                                         || !(std::abs(hinted) > reach);
                      }
              }
            std::cout << what << ": " << n_hinted
                      << " cell points with a hint, " << n_hinted_near
                      << " within reach, " << hint_errors << " differences"
                      << std::endl;
            ok &= cellfront_tests::check(what + ": hinted queries agree",
                                         hint_errors == 0);
          }
    }
  return ok ? 0 : 1;
}
