#pragma once

#include <cellfront/front/triangulated_surface.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <array>
#include <utility>
#include <vector>

namespace cellfront
{
  namespace front
  {
    /**
     * The triangles of a closed surface sorted into a uniform grid of cubic
     * bins, for signed distances that cost O(1) per point instead of
     * O(triangles): the 3D counterpart of SegmentGrid.
     * - The sign (inside or not) by the crossing number of the ray from the
     *   point along +x, counted over the triangles whose (y, z) range
     *   overlaps the point's pencil of bins (a superset of those the ray can
     *   cross). The test is watertight: each edge function is computed from
     *   its two vertices in one fixed order, whichever triangle asks, and a
     *   ray through an edge or a vertex is decided as if the point were
     *   moved by (0, delta, delta^2) (simulation of simplicity), so such a
     *   ray is counted in exactly one of the triangles that meet there.
     * - The distance exactly when it is at most `reach`, from the triangles
     *   of the bins within `reach` of the point; beyond it, only that it is
     *   larger. Within reach the sign comes from the nearest triangle's
     *   pseudo-normals instead of the ray (signed_distance()).
     * Build it anew when the vertices move.
     */
    class TriangleGrid
    {
    public:
      /// What queries at nearby points in a row can share (the quadrature
      /// points of one mesh cell): the triangles that can be within reach
      /// of any of them (restrict_hint()), gathered once instead of from the
      /// bins at every point; the last point's nearest triangle, whose
      /// distance bounds the next point's from the start, so that most
      /// candidates are rejected by their bounding sphere; and the crossings
      /// of the last ray, which a point with the same y and z reuses. The
      /// distances within reach and the signs are those without it. One per
      /// caller and surface.
      struct QueryHint
      {
        bool                      restricted = false;
        std::vector<unsigned int> candidates;
        unsigned int              nearest = static_cast<unsigned int>(-1);
        bool                      has_ray = false;
        double                    ray_y = 0., ray_z = 0.;
        std::vector<double>       crossings;
      };

      TriangleGrid(const TriangulatedSurface &surface, const double bin_size);

      /// The signed distance of p (negative inside), exact when its
      /// magnitude is at most `reach`; otherwise a value of the right sign
      /// whose magnitude exceeds `reach`.
      double
      signed_distance(const dealii::Point<3> &p,
                      const double            reach,
                      QueryHint              *hint = nullptr) const;

      /// Restricts the distance queries with `hint` to the triangles that
      /// can lie within `reach` of a point within `radius` of `centre`:
      /// queries at such points with that reach keep their answers, farther
      /// points must not use the hint.
      void
      restrict_hint(const dealii::Point<3> &centre,
                    const double            radius,
                    const double            reach,
                    QueryHint              &hint) const;

      /// Whether p lies inside the surface (the crossing test alone).
      bool
      inside(const dealii::Point<3> &p, QueryHint *hint = nullptr) const;

      /// The surface's bounding box (lowest and highest corner).
      std::pair<dealii::Point<3>, dealii::Point<3>>
      bounding_box() const
      {
        return {lowest, highest};
      }

    private:
      std::vector<dealii::Point<3>>              x;
      std::vector<TriangulatedSurface::Triangle> triangles;
      /// Each triangle's centroid and the radius of the sphere about it
      /// that holds the triangle: most candidates are rejected with one
      /// distance to it.
      std::vector<dealii::Point<3>> centroids;
      std::vector<double>           radii;
      /// Outward unit normals of the faces; per vertex the angle-weighted
      /// sum of its faces'; per triangle and edge (corners i, i + 1 mod 3)
      /// the sum of the two faces' that share it (zero: none).
      std::vector<dealii::Tensor<1, 3>>                face_normals;
      std::vector<dealii::Tensor<1, 3>>                vertex_normals;
      std::vector<std::array<dealii::Tensor<1, 3>, 3>> edge_normals;
      double                                           h;
      dealii::Point<3>                                 lowest, highest;
      int                                              n[3];
      /// Triangles whose bounding box overlaps bin (i, j, k), at
      /// i + n0 (j + n1 k).
      std::vector<std::vector<unsigned int>> bins;
      /// Triangles whose (y, z) range overlaps pencil (j, k), at j + n1 k.
      std::vector<std::vector<unsigned int>> pencils;

      int
      bin(const unsigned int direction, const double coordinate) const;

      void
      compute_pseudo_normals();

      /// f(t) for every triangle t of the bins that the box p +- extent
      /// overlaps (a triangle in several of them more than once).
      template <typename F>
      void
      for_each_near(const dealii::Point<3> &p,
                    const double            extent,
                    const F                &f) const
      {
        int lo[3], hi[3];
        for (unsigned int d = 0; d < 3; ++d)
          {
            lo[d] = bin(d, p[d] - extent);
            hi[d] = bin(d, p[d] + extent);
          }
        for (int k = lo[2]; k <= hi[2]; ++k)
          for (int j = lo[1]; j <= hi[1]; ++j)
            for (int i = lo[0]; i <= hi[0]; ++i)
              for (const unsigned int t : bins[i + n[0] * (j + n[1] * k)])
                f(t);
      }
    };
  } // namespace front
} // namespace cellfront
