#pragma once

#include <deal.II/base/point.h>

#include <utility>
#include <vector>

namespace cellfront
{
  namespace front
  {
    /**
     * The segments of a closed polygon (a front's markers) sorted into a
     * uniform grid of square bins, for signed distances that cost O(1) per
     * point instead of O(markers):
     * - the sign (inside or not) by the crossing number along +x, counted
     *   over the segments of the point's bin row only (a superset of those
     *   the ray can cross, so the count is Front::signed_distance()'s);
     * - the distance exactly when it is at most `reach`, from the segments
     *   of the bins within `reach` of the point (they hold every segment
     *   that comes that close); beyond it, only that it is larger.
     * Build it anew when the markers move.
     */
    class SegmentGrid
    {
    public:
      /// Sort the segments x[k] -> x[k+1 mod n] into bins of edge `bin_size`.
      SegmentGrid(const std::vector<dealii::Point<2>> &x,
                  const double                         bin_size);

      /// The signed distance of p (negative inside), exact when its
      /// magnitude is at most `reach`; otherwise a value of the right sign
      /// whose magnitude exceeds `reach`.
      double
      signed_distance(const dealii::Point<2> &p, const double reach) const;

      /// The polygon's bounding box (lowest and highest corner).
      std::pair<dealii::Point<2>, dealii::Point<2>>
      bounding_box() const
      {
        return {origin, highest};
      }

    private:
      std::vector<dealii::Point<2>> x;
      double                        h;
      dealii::Point<2>              origin, highest;
      int                           nx, ny;
      /// Segments whose bounding box overlaps bin (i, j), at i + nx j.
      std::vector<std::vector<unsigned int>> bins;
      /// Segments whose y-range overlaps bin row j.
      std::vector<std::vector<unsigned int>> rows;

      int
      column(const double x_coordinate) const;
      int
      row(const double y_coordinate) const;
    };
  } // namespace front
} // namespace cellfront
