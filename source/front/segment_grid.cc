#include <cellfront/front/segment_grid.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cellfront
{
  namespace front
  {
    using namespace dealii;

    SegmentGrid::SegmentGrid(const std::vector<Point<2>> &markers,
                             const double                 bin_size)
      : x(markers)
      , h(bin_size)
    {
      Point<2> lo = x[0], hi = x[0];
      for (const auto &p : x)
        for (unsigned int d = 0; d < 2; ++d)
          {
            lo[d] = std::min(lo[d], p[d]);
            hi[d] = std::max(hi[d], p[d]);
          }
      origin  = lo;
      highest = hi;
      nx      = 1 + static_cast<int>((hi[0] - lo[0]) / h);
      ny      = 1 + static_cast<int>((hi[1] - lo[1]) / h);
      bins.resize(static_cast<std::size_t>(nx) * ny);
      rows.resize(ny);
      const unsigned int n = x.size();
      for (unsigned int k = 0; k < n; ++k)
        {
          const Point<2> &a = x[k], &b = x[(k + 1) % n];
          const int       i0 = column(std::min(a[0], b[0])),
                    i1       = column(std::max(a[0], b[0]));
          const int j0       = row(std::min(a[1], b[1])),
                    j1       = row(std::max(a[1], b[1]));
          for (int j = j0; j <= j1; ++j)
            {
              rows[j].push_back(k);
              for (int i = i0; i <= i1; ++i)
                bins[i + nx * j].push_back(k);
            }
        }
    }



    int
    SegmentGrid::column(const double x_coordinate) const
    {
      return std::clamp(static_cast<int>(
                          std::floor((x_coordinate - origin[0]) / h)),
                        0,
                        nx - 1);
    }



    int
    SegmentGrid::row(const double y_coordinate) const
    {
      return std::clamp(static_cast<int>(
                          std::floor((y_coordinate - origin[1]) / h)),
                        0,
                        ny - 1);
    }



    double
    SegmentGrid::signed_distance(const Point<2> &p, const double reach) const
    {
      const unsigned int n = x.size();

      // Inside: the same crossing test as Front::signed_distance(), over the
      // segments whose y-range overlaps p's row (all segments that can
      // straddle p[1]). Outside the rows' range no segment straddles it.
      bool inside = false;
      if (p[1] >= origin[1] && p[1] <= origin[1] + ny * h)
        for (const unsigned int k : rows[row(p[1])])
          {
            const Point<2> &a = x[k], &b = x[(k + 1) % n];
            if ((a[1] > p[1]) != (b[1] > p[1]))
              {
                const double xc
                  = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * (b[0] - a[0]);
                if (p[0] < xc)
                  inside = !inside;
              }
          }

      // The distance, from the bins within reach.
      double min_dist = std::numeric_limits<double>::max();
      if (p[0] + reach >= origin[0] && p[0] - reach <= origin[0] + nx * h
          && p[1] + reach >= origin[1] && p[1] - reach <= origin[1] + ny * h)
        {
          const int i0 = column(p[0] - reach), i1 = column(p[0] + reach);
          const int j0 = row(p[1] - reach), j1 = row(p[1] + reach);
          for (int j = j0; j <= j1; ++j)
            for (int i = i0; i <= i1; ++i)
              for (const unsigned int k : bins[i + nx * j])
                {
                  const Point<2>    &a = x[k], &b = x[(k + 1) % n];
                  const Tensor<1, 2> s = b - a;
                  const double t = std::clamp(((p - a) * s) / (s * s), 0., 1.);
                  min_dist       = std::min(min_dist, (p - (a + t * s)).norm());
                }
        }
      if (!(min_dist <= reach))
        min_dist = std::max(min_dist, 2. * reach + 1e-300);
      return inside ? -min_dist : min_dist;
    }
  } // namespace front
} // namespace cellfront
