#include <cellfront/front/triangle_grid.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>

namespace cellfront
{
  namespace front
  {
    using namespace dealii;

    namespace
    {
      /**
       * Which side of the projected edge a -> b (vertex indices ia, ib) the
       * projected point p lies on, in the (y, z) plane: +1 left, -1 right,
       * 0 only for an edge that projects to a point. Computed from the
       * vertex with the lower index, so the two triangles of an edge get
       * exactly opposite answers; exact zeros are decided for the point
       * moved by (delta, delta^2) in (y, z).
       */
      int
      side(const Point<3>    &p,
           const Point<3>    &a,
           const Point<3>    &b,
           const unsigned int ia,
           const unsigned int ib)
      {
        const bool      swap = ib < ia;
        const Point<3> &u = swap ? b : a, &v = swap ? a : b;
        const double    dy = v[1] - u[1], dz = v[2] - u[2];
        const double    e = dy * (p[2] - u[2]) - dz * (p[1] - u[1]);
        int             s = (e > 0) - (e < 0);
        if (s == 0)
          s = (-dz > 0) - (-dz < 0);
        if (s == 0)
          s = (dy > 0) - (dy < 0);
        return swap ? -s : s;
      }

      /// The edge function of a -> b at p in (y, z), unsigned order as
      /// given (for the barycentric weights only).
      double
      edge(const Point<3> &p, const Point<3> &a, const Point<3> &b)
      {
        return (b[1] - a[1]) * (p[2] - a[2]) - (b[2] - a[2]) * (p[1] - a[1]);
      }

      /// Where on its triangle a closest point lies: at a corner, on an
      /// edge (corners i -> i + 1 mod 3) or inside.
      enum class Feature
      {
        corner_0,
        corner_1,
        corner_2,
        edge_01,
        edge_12,
        edge_20,
        face
      };

      /// The closest point to p on the triangle a, b, c (Ericson, Real-Time
      /// Collision Detection, 5.1.5: by the Voronoi region of p), and the
      /// region's feature.
      Point<3>
      closest_point(const Point<3> &p,
                    const Point<3> &a,
                    const Point<3> &b,
                    const Point<3> &c,
                    Feature        &feature)
      {
        const Tensor<1, 3> ab = b - a, ac = c - a, ap = p - a;
        const double       d1 = ab * ap, d2 = ac * ap;
        if (d1 <= 0 && d2 <= 0)
          return feature = Feature::corner_0, a;
        const Tensor<1, 3> bp = p - b;
        const double       d3 = ab * bp, d4 = ac * bp;
        if (d3 >= 0 && d4 <= d3)
          return feature = Feature::corner_1, b;
        const double vc = d1 * d4 - d3 * d2;
        if (vc <= 0 && d1 >= 0 && d3 <= 0)
          return feature = Feature::edge_01, a + d1 / (d1 - d3) * ab;
        const Tensor<1, 3> cp = p - c;
        const double       d5 = ab * cp, d6 = ac * cp;
        if (d6 >= 0 && d5 <= d6)
          return feature = Feature::corner_2, c;
        const double vb = d5 * d2 - d1 * d6;
        if (vb <= 0 && d2 >= 0 && d6 <= 0)
          return feature = Feature::edge_20, a + d2 / (d2 - d6) * ac;
        const double va = d3 * d6 - d5 * d4;
        if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
          return feature = Feature::edge_12,
                 b + (d4 - d3) / ((d4 - d3) + (d5 - d6)) * (c - b);
        const double denominator = 1. / (va + vb + vc);
        feature                  = Feature::face;
        return a + (vb * denominator) * ab + (vc * denominator) * ac;
      }

      /// The angle at corner a of the triangle a, b, c.
      double
      corner_angle(const Point<3> &a, const Point<3> &b, const Point<3> &c)
      {
        const Tensor<1, 3> u = b - a, v = c - a;
        return std::atan2(cross_product_3d(u, v).norm(), u * v);
      }
    } // namespace



    TriangleGrid::TriangleGrid(const TriangulatedSurface &surface,
                               const double               bin_size)
      : x(surface.positions())
      , triangles(surface.connectivity())
      , h(bin_size)
      , lowest(x[0])
      , highest(x[0])
    {
      for (const auto &p : x)
        for (unsigned int d = 0; d < 3; ++d)
          {
            lowest[d]  = std::min(lowest[d], p[d]);
            highest[d] = std::max(highest[d], p[d]);
          }
      for (unsigned int d = 0; d < 3; ++d)
        n[d] = 1 + static_cast<int>((highest[d] - lowest[d]) / h);
      bins.resize(static_cast<std::size_t>(n[0]) * n[1] * n[2]);
      pencils.resize(static_cast<std::size_t>(n[1]) * n[2]);
      centroids.resize(triangles.size());
      radii.resize(triangles.size());
      for (unsigned int t = 0; t < triangles.size(); ++t)
        {
          const auto &v = triangles[t];
          centroids[t]  = Point<3>((x[v[0]] + x[v[1]] + x[v[2]]) / 3.);
          for (const unsigned int i : v)
            radii[t] = std::max(radii[t], centroids[t].distance(x[i]));
          int lo[3], hi[3];
          for (unsigned int d = 0; d < 3; ++d)
            {
              double a = x[triangles[t][0]][d], b = a;
              for (const unsigned int v : triangles[t])
                {
                  a = std::min(a, x[v][d]);
                  b = std::max(b, x[v][d]);
                }
              lo[d] = bin(d, a);
              hi[d] = bin(d, b);
            }
          for (int k = lo[2]; k <= hi[2]; ++k)
            for (int j = lo[1]; j <= hi[1]; ++j)
              {
                pencils[j + n[1] * k].push_back(t);
                for (int i = lo[0]; i <= hi[0]; ++i)
                  bins[i + n[0] * (j + n[1] * k)].push_back(t);
              }
        }
      compute_pseudo_normals();
    }



    void
    TriangleGrid::compute_pseudo_normals()
    {
      // Unit face normals, oriented outward: the triangles' own orientation,
      // flipped if it encloses a negative volume.
      double volume = 0.;
      face_normals.resize(triangles.size());
      for (unsigned int t = 0; t < triangles.size(); ++t)
        {
          const auto        &v = triangles[t];
          const Tensor<1, 3> n
            = cross_product_3d(x[v[1]] - x[v[0]], x[v[2]] - x[v[0]]);
          volume += x[v[0]] * n;
          const double norm = n.norm();
          face_normals[t]   = norm > 0 ? n / norm : Tensor<1, 3>();
        }
      if (volume < 0)
        for (auto &n : face_normals)
          n = -n;
      // Corners: the angle-weighted sum of the faces around the vertex.
      // Edges: the sum of the two faces that share it; an edge with another
      // number of faces (an open or non-manifold surface) gets none, and
      // its points take the ray test.
      vertex_normals.assign(x.size(), Tensor<1, 3>());
      edge_normals.assign(triangles.size(), {});
      // Every side (triangle, edge) keyed by its edge's vertices, lower
      // first; sorted, the sides of one edge are neighbours.
      std::vector<std::array<std::uint64_t, 2>> sides;
      sides.reserve(3 * triangles.size());
      for (unsigned int t = 0; t < triangles.size(); ++t)
        for (unsigned int i = 0; i < 3; ++i)
          {
            const unsigned int a = triangles[t][i],
                               b = triangles[t][(i + 1) % 3],
                               c = triangles[t][(i + 2) % 3];
            vertex_normals[a]
              += corner_angle(x[a], x[b], x[c]) * face_normals[t];
            sides.push_back(
              {{(std::uint64_t(std::min(a, b)) << 32) | std::max(a, b),
                3 * std::uint64_t(t) + i}});
          }
      std::sort(sides.begin(), sides.end());
      for (std::size_t first = 0, next; first < sides.size(); first = next)
        {
          for (next = first + 1;
               next < sides.size() && sides[next][0] == sides[first][0];
               ++next)
            ;
          if (next - first != 2)
            continue;
          const std::uint64_t s0 = sides[first][1], s1 = sides[first + 1][1];
          const Tensor<1, 3>  n = face_normals[s0 / 3] + face_normals[s1 / 3];
          edge_normals[s0 / 3][s0 % 3] = n;
          edge_normals[s1 / 3][s1 % 3] = n;
        }
    }



    int
    TriangleGrid::bin(const unsigned int direction,
                      const double       coordinate) const
    {
      return std::clamp(static_cast<int>(
                          std::floor((coordinate - lowest[direction]) / h)),
                        0,
                        n[direction] - 1);
    }



    void
    TriangleGrid::restrict_hint(const Point<3> &centre,
                                const double    radius,
                                const double    reach,
                                QueryHint      &hint) const
    {
      // Every triangle within reach of a point within radius of the centre
      // overlaps a bin of the box centre +- (radius + reach), and its
      // bounding sphere comes within radius + reach of the centre.
      const double extent = radius + reach;
      hint.candidates.clear();
      for_each_near(centre, extent, [&](const unsigned int t) {
        const double bound = extent + radii[t];
        if (centre.distance_square(centroids[t]) <= bound * bound)
          hint.candidates.push_back(t);
      });
      std::sort(hint.candidates.begin(), hint.candidates.end());
      hint.candidates.erase(std::unique(hint.candidates.begin(),
                                        hint.candidates.end()),
                            hint.candidates.end());
      hint.restricted = true;
    }



    bool
    TriangleGrid::inside(const Point<3> &p, QueryHint *hint) const
    {
      for (unsigned int d = 0; d < 3; ++d)
        if (p[d] < lowest[d] || p[d] > highest[d])
          return false;
      // The x at which the ray along x through (p_y, p_z) crosses the
      // surface; p is inside if an odd number of them lie beyond it.
      std::vector<double>  own;
      std::vector<double> &crossings = hint ? hint->crossings : own;
      if (!hint || !hint->has_ray || hint->ray_y != p[1] || hint->ray_z != p[2])
        {
          crossings.clear();
          for (const unsigned int t :
               pencils[bin(1, p[1]) + n[1] * bin(2, p[2])])
            {
              const auto     &v = triangles[t];
              const Point<3> &a = x[v[0]], &b = x[v[1]], &c = x[v[2]];
              const int       s = side(p, a, b, v[0], v[1]);
              if (s == 0 || side(p, b, c, v[1], v[2]) != s
                  || side(p, c, a, v[2], v[0]) != s)
                continue;
              // Where the ray's line meets the triangle's plane.
              const double wa = edge(p, b, c), wb = edge(p, c, a),
                           wc = edge(p, a, b), sum = wa + wb + wc;
              if (sum == 0.)
                continue;
              crossings.push_back((wa * a[0] + wb * b[0] + wc * c[0]) / sum);
            }
          if (hint)
            {
              hint->has_ray = true;
              hint->ray_y   = p[1];
              hint->ray_z   = p[2];
            }
        }
      bool inside = false;
      for (const double x_hit : crossings)
        if (x_hit > p[0])
          inside = !inside;
      return inside;
    }



    double
    TriangleGrid::signed_distance(const Point<3> &p,
                                  const double    reach,
                                  QueryHint      *hint) const
    {
      double       min_distance = std::numeric_limits<double>::max();
      unsigned int nearest      = static_cast<unsigned int>(-1);
      // The nearest triangle's closest point and its feature, for the sign.
      Point<3>   closest;
      Feature    feature, nearest_feature = Feature::face;
      const auto distance_to = [&](const unsigned int t, Point<3> &c) {
        const auto &v = triangles[t];
        c             = closest_point(p, x[v[0]], x[v[1]], x[v[2]], feature);
        return p.distance(c);
      };
      // A triangle within reach is one the bins below hold, so starting
      // from it changes only how many candidates are rejected early.
      if (hint && hint->nearest < triangles.size())
        {
          const double d = distance_to(hint->nearest, closest);
          if (d <= reach)
            {
              min_distance    = d;
              nearest         = hint->nearest;
              nearest_feature = feature;
            }
        }
      const auto consider = [&](const unsigned int t) {
        // Only triangles that may come closer than both the closest so far
        // and the reach.
        const double bound = std::min(min_distance, reach) + radii[t];
        if (t == nearest || p.distance_square(centroids[t]) > bound * bound)
          return;
        Point<3>     c;
        const double d = distance_to(t, c);
        if (d < min_distance)
          {
            min_distance    = d;
            nearest         = t;
            nearest_feature = feature;
            closest         = c;
          }
      };
      bool near = true;
      for (unsigned int d = 0; d < 3; ++d)
        near = near && p[d] + reach >= lowest[d] && p[d] - reach <= highest[d];
      if (near && hint && hint->restricted)
        for (const unsigned int t : hint->candidates)
          consider(t);
      else if (near)
        for_each_near(p, reach, consider);
      if (hint)
        hint->nearest
          = min_distance <= reach ? nearest : static_cast<unsigned int>(-1);
      if (!(min_distance <= reach))
        return inside(p, hint) ? -std::max(min_distance, 2. * reach + 1e-300) :
                                 std::max(min_distance, 2. * reach + 1e-300);
      // Within reach, the sign from the nearest triangle: p lies outside
      // where p - c points along the pseudo-normal of the feature c lies on
      // (the face's normal, the sum of an edge's two, the angle-weighted sum
      // at a corner), for a closed surface the sign of the crossing test
      // (Baerentzen & Aanaes 2005), at no cost beyond the distance's instead
      // of a ray's. A zero product (p on the surface, or a feature without a
      // pseudo-normal) takes the ray.
      const auto  &v = triangles[nearest];
      Tensor<1, 3> normal;
      switch (nearest_feature)
        {
          case Feature::corner_0:
          case Feature::corner_1:
          case Feature::corner_2:
            normal = vertex_normals[v[static_cast<int>(nearest_feature)]];
            break;
          case Feature::edge_01:
          case Feature::edge_12:
          case Feature::edge_20:
            normal
              = edge_normals[nearest][static_cast<int>(nearest_feature) - 3];
            break;
          case Feature::face:
            normal = face_normals[nearest];
            break;
        }
      const double side = (p - closest) * normal;
      if (side > 0)
        return min_distance;
      if (side < 0)
        return -min_distance;
      return inside(p, hint) ? -min_distance : min_distance;
    }
  } // namespace front
} // namespace cellfront
