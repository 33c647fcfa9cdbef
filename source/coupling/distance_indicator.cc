#include <cellfront/coupling/distance_indicator.h>

#include <algorithm>
#include <cmath>

namespace cellfront
{
  namespace coupling
  {
    using namespace dealii;

    namespace
    {
      /// Smoothed Heaviside of s over [-eps, eps] (eps = 0: sharp).
      double
      heaviside(const double s, const double eps)
      {
        if (s <= -eps)
          return 0.;
        if (s >= eps)
          return 1.;
        return 0.5 * (1. + s / eps + std::sin(M_PI * s / eps) / M_PI);
      }
    } // namespace



    template <int dim>
    DistanceIndicator<dim>::DistanceIndicator(
      const Triangulation<dim> &triangulation,
      const double              smoothing_width)
      : triangulation(triangulation)
      , eps(smoothing_width)
    {
      // Cached values belong to a mesh: forget them when it changes.
      mesh_changed = triangulation.signals.any_change.connect([this]() {
        cache.clear();
      });
    }



    template <int dim>
    DistanceIndicator<dim>::~DistanceIndicator()
    {
      mesh_changed.disconnect();
    }



    template <int dim>
    void
    DistanceIndicator<dim>::update(const Cells &cells)
    {
      cache.clear();
      membranes.clear();
      nuclei.clear();
      updated = true;
      // Bins of about the smoothing width (or two segments or edges, if
      // wider): a point near the front then looks at a few bins.
      for (const auto &c : cells)
        if constexpr (dim == 2)
          {
            const auto grid = [this](const front::Front<2> &f) {
              const double segment
                = std::sqrt(f.reference_area() * M_PI) * 2. / f.n_markers();
              return std::make_unique<Grid>(f.positions(),
                                            std::max(eps, 2. * segment));
            };
            membranes.push_back(grid(c.membrane));
            nuclei.push_back(c.nucleus ? grid(*c.nucleus) : nullptr);
          }
        else
          {
            const auto grid = [this](const front::TriangulatedSurface &s) {
              return std::make_unique<Grid>(s,
                                            std::max(eps,
                                                     2. * s.longest_edge()));
            };
            membranes.push_back(grid(c.membrane));
            nuclei.push_back(c.nucleus ? grid(c.nucleus->membrane) : nullptr);
          }
    }



    template <int dim>
    void
    DistanceIndicator<dim>::values(const CellIterator            &cell,
                                   const std::vector<Point<dim>> &points,
                                   std::vector<double>           &cytoplasm,
                                   std::vector<double>           &nucleus) const
    {
      Assert(updated, ExcMessage("update() was not called before values()."));
      if (cache.empty())
        cache.resize(triangulation.n_active_cells());
      CachedCell &entry = cache[cell->active_cell_index()];
      if (entry.points != points)
        {
          evaluate(cell, points, entry.cytoplasm, entry.nucleus);
          entry.points = points;
        }
      cytoplasm = entry.cytoplasm;
      nucleus   = entry.nucleus;
    }



    template <int dim>
    void
    DistanceIndicator<dim>::evaluate(const CellIterator            &cell,
                                     const std::vector<Point<dim>> &points,
                                     std::vector<double>           &cytoplasm,
                                     std::vector<double> &nucleus) const
    {
      cytoplasm.assign(points.size(), 0.);
      nucleus.assign(points.size(), 0.);
      const Point<dim> centre   = cell->center();
      const double     half_box = 0.5 * cell->diameter();
      const auto add = [&](const Grid &grid, std::vector<double> &values) {
        // Skip cells whose box misses the front's box widened by eps.
        const auto box = grid.bounding_box();
        for (unsigned int d = 0; d < dim; ++d)
          if (centre[d] + half_box < box.first[d] - eps
              || centre[d] - half_box > box.second[d] + eps)
            return;
        const double d_centre = grid.signed_distance(centre, eps + half_box);
        if (std::abs(d_centre) > eps + half_box)
          {
            // The whole cell lies on one side, beyond the smoothing.
            if (d_centre < 0)
              std::fill(values.begin(), values.end(), 1.);
            return;
          }
        // In 3D the points of one cell in a row share what they can
        // (front::TriangleGrid::QueryHint).
        [[maybe_unused]] std::
          conditional_t<dim == 3, front::TriangleGrid::QueryHint, int>
            hint{};
        if constexpr (dim == 3)
          grid.restrict_hint(centre, half_box, eps, hint);
        for (unsigned int q = 0; q < points.size(); ++q)
          {
            double distance;
            if constexpr (dim == 3)
              distance = grid.signed_distance(points[q], eps, &hint);
            else
              distance = grid.signed_distance(points[q], eps);
            values[q] = std::min(1., values[q] + heaviside(-distance, eps));
          }
      };
      for (unsigned int i = 0; i < membranes.size(); ++i)
        {
          add(*membranes[i], cytoplasm);
          if (nuclei[i])
            add(*nuclei[i], nucleus);
        }
    }

    template class DistanceIndicator<2>;
    template class DistanceIndicator<3>;

    namespace
    {
      [[maybe_unused]] const bool smoothed_registered = register_indicator(
        "smoothed distance",
        "a smoothed Heaviside of the signed distance to the front, over "
        "the kernel's support (2 h_e with the cosine kernel) times 'indicator "
        "width factor' on each side.",
        [](const auto &setup) {
          constexpr int dim = std::decay_t<decltype(setup)>::dimension;
          return std::make_unique<DistanceIndicator<dim>>(
            *setup.triangulation,
            setup.smoothing_width);
        },
        IndicatorRegistry<2>::Default::yes);

      [[maybe_unused]] const bool sharp_registered = register_indicator(
        "sharp distance",
        "the exact inside/outside test at each quadrature point.",
        [](const auto &setup) {
          constexpr int dim = std::decay_t<decltype(setup)>::dimension;
          return std::make_unique<DistanceIndicator<dim>>(*setup.triangulation,
                                                          0.);
        });
    } // namespace
  }   // namespace coupling
} // namespace cellfront
