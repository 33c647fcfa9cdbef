#pragma once

#include <cellfront/adhesion/microvilli.h>

#include <algorithm>
#include <vector>

namespace cellfront
{
  namespace diagnostics
  {
    /**
     * When the cells let go of the wall: the detachment time is the time the
     * last bond of the last attached cell broke, forgotten if a bond forms
     * again. Times in solver units.
     */
    class DetachmentMonitor
    {
    public:
      /// `stop_after`: how long after detachment a run may stop (0: never).
      explicit DetachmentMonitor(const double stop_after)
        : stop_after(stop_after)
      {}

      /// The bonds after a step that ended at time t.
      void
      update(const double                                    t,
             const std::vector<adhesion::MicrovilliSummary> &summaries)
      {
        const bool bonded
          = std::any_of(summaries.begin(), summaries.end(), [](const auto &a) {
              return a.bonded > 0;
            });
        if (bonded)
          detached_at = -1.;
        else if (detached_at < 0)
          detached_at = t;
        now = t;
      }

      bool
      detached() const
      {
        return detached_at >= 0;
      }

      /// The contact time t_c (negative while a bond holds).
      double
      detachment_time() const
      {
        return detached_at;
      }

      /// Detached for long enough to stop the run.
      bool
      done() const
      {
        return detached() && stop_after > 0 && now - detached_at >= stop_after;
      }

      /// Read or write the bookkeeping (checkpoints:
      /// cellfront/core/archive.h).
      template <class Archive>
      void
      serialize(Archive &ar)
      {
        ar(detached_at, now);
      }

    private:
      double stop_after;
      double detached_at = -1.;
      double now         = 0.;
    };
  } // namespace diagnostics
} // namespace cellfront
