#pragma once

#include <deal.II/base/point.h>

#include <array>
#include <cmath>
#include <unordered_map>
#include <vector>

namespace cellfront
{
  namespace coupling
  {
    /// Markers sorted into square (cubic) bins of a given size, to find
    /// the markers near a cell without looking at all of them.
    template <int dim>
    class MarkerBins
    {
    public:
      MarkerBins(const std::vector<dealii::Point<dim>> &markers,
                 const double                           size)
        : size(size)
      {
        for (unsigned int m = 0; m < markers.size(); ++m)
          {
            Key k;
            for (unsigned int d = 0; d < dim; ++d)
              {
                k[d]       = bin(markers[m][d]);
                lowest[d]  = m == 0 ? k[d] : std::min(lowest[d], k[d]);
                highest[d] = m == 0 ? k[d] : std::max(highest[d], k[d]);
              }
            bins[k].push_back(m);
          }
      }

      /// Markers in the bins that overlap [lo, hi].
      template <typename F>
      void
      for_each_near(const dealii::Point<dim> &lo,
                    const dealii::Point<dim> &hi,
                    F                         f) const
      {
        // Only the range of occupied bins: a coarse cell far from the
        // fronts would otherwise look up every empty bin of its box.
        if (bins.empty())
          return;
        Key first, last;
        for (unsigned int d = 0; d < dim; ++d)
          {
            first[d] = std::max(bin(lo[d]), lowest[d]);
            last[d]  = std::min(bin(hi[d]), highest[d]);
            if (first[d] > last[d])
              return;
          }
        // All bins first <= k <= last, the first coordinate fastest.
        Key k = first;
        while (true)
          {
            const auto it = bins.find(k);
            if (it != bins.end())
              for (const unsigned int m : it->second)
                f(m);
            unsigned int d = 0;
            for (; d < dim; ++d)
              if (k[d] < last[d])
                {
                  ++k[d];
                  break;
                }
              else
                k[d] = first[d];
            if (d == dim)
              return;
          }
      }

    private:
      using Key = std::array<long, dim>;
      struct Hash
      {
        std::size_t
        operator()(const Key &k) const
        {
          std::size_t hash = 0;
          for (const long i : k)
            hash = hash * 1000003u ^ std::hash<long>()(i);
          return hash;
        }
      };

      long
      bin(const double x) const
      {
        return static_cast<long>(std::floor(x / size));
      }
      double                                                   size;
      std::unordered_map<Key, std::vector<unsigned int>, Hash> bins;
      /// The smallest and largest occupied bin in each direction.
      Key lowest{}, highest{};
    };
  } // namespace coupling
} // namespace cellfront
