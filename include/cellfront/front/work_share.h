#pragma once

#include <cstdint>
#include <utility>

namespace cellfront
{
  namespace front
  {
    /**
     * One rank's share of a loop over a membrane's triangles or hinges: the
     * items split evenly, in order, into `n_parts` contiguous parts, this
     * rank taking part `part`. The markers are stored on every rank, and
     * the coupling is owner-computes by fluid cell; with this share the
     * per-element membrane work is owner-computes too (each rank its part,
     * the results summed or reduced over the ranks). A contiguous split by
     * index, not by the fluid cell the element lies in: a cell's membrane
     * sits on one or two ranks' cells (doc/detachment_3d.md, "Cost"), and
     * the split by index keeps every rank's part equal. The default is the
     * whole loop. (deal.II's Utilities::create_evenly_distributed_partitioning
     * makes the same kind of split as an IndexSet; this range is that split
     * without building an IndexSet per membrane per step, in a header every
     * membrane file includes.)
     */
    struct WorkShare
    {
      unsigned int part    = 0;
      unsigned int n_parts = 1;

      /// [begin, end) of this part of the items 0, ..., n - 1.
      std::pair<unsigned int, unsigned int>
      range(const unsigned int n) const
      {
        const auto bound = [n, this](const unsigned int p) {
          return static_cast<unsigned int>(static_cast<std::uint64_t>(n) * p
                                           / n_parts);
        };
        return {bound(part), bound(part + 1)};
      }
    };
  } // namespace front
} // namespace cellfront
