#include <cellfront/front/surface_cell.h>

#include <algorithm>

namespace cellfront
{
  namespace front
  {
    using namespace dealii;

    ElasticSurface
    make_elastic_surface(TriangulatedSurface               membrane,
                         std::shared_ptr<const SurfaceLaw> law,
                         const double                      kappa)
    {
      ElasticSurface surface{std::move(membrane),
                             nullptr,
                             std::move(law),
                             nullptr,
                             0.,
                             0.};
      surface.reference
        = std::make_shared<const SurfaceReference>(surface.membrane);
      if (kappa > 0)
        surface.bending
          = std::make_shared<const SurfaceBending>(surface.membrane, kappa);
      surface.reference_volume = surface.membrane.volume();
      surface.reference_area   = surface.membrane.area();
      return surface;
    }



    SurfaceCell
    make_surface_cell(TriangulatedSurface               membrane,
                      std::shared_ptr<const SurfaceLaw> law,
                      const double                      kappa)
    {
      return SurfaceCell{
        {make_elastic_surface(std::move(membrane), std::move(law), kappa)},
        std::nullopt};
    }



    std::vector<Point<3>>
    all_vertices(const std::vector<SurfaceCell> &cells)
    {
      std::vector<Point<3>> x;
      for_each_surface(cells, [&x](const ElasticSurface &s) {
        x.insert(x.end(),
                 s.membrane.positions().begin(),
                 s.membrane.positions().end());
      });
      return x;
    }



    std::vector<Tensor<1, 3>>
    surface_forces(const std::vector<SurfaceCell> &cells,
                   const WorkShare                &share)
    {
      std::vector<Tensor<1, 3>> all, one;
      for_each_surface(cells, [&](const ElasticSurface &s) {
        one.clear();
        add_surface_elastic_forces(s.membrane,
                                   *s.reference,
                                   *s.law,
                                   one,
                                   share);
        if (s.bending)
          s.bending->add_forces(s.membrane, one, share);
        all.insert(all.end(), one.begin(), one.end());
      });
      return all;
    }



    double
    surface_energy(const std::vector<SurfaceCell> &cells)
    {
      double energy = 0.;
      for_each_surface(cells, [&energy](const ElasticSurface &s) {
        energy += surface_elastic_energy(s.membrane, *s.reference, *s.law);
        if (s.bending)
          energy += s.bending->energy(s.membrane);
      });
      return energy;
    }



    double
    stiffest_triangle(const ElasticSurface &c, const WorkShare &share)
    {
      double stiffest          = 0.;
      const auto [first, last] = share.range(c.membrane.n_triangles());
      for (unsigned int t = first; t < last; ++t)
        {
          const auto [l1, l2]
            = principal_stretches(c.membrane, *c.reference, t);
          // Central differences of the closed-form tensions: exact to
          // O(delta^2), and no law needs a second derivative of its own.
          const double delta = 1e-4;
          const auto   up1   = c.law->principal_tensions(l1 + delta, l2);
          const auto   down1 = c.law->principal_tensions(l1 - delta, l2);
          const auto   up2   = c.law->principal_tensions(l1, l2 + delta);
          const auto   down2 = c.law->principal_tensions(l1, l2 - delta);
          stiffest           = std::max({stiffest,
                                         (up1.first - down1.first) / (2. * delta),
                                         (up2.second - down2.second) / (2. * delta)});
        }
      return stiffest;
    }
  } // namespace front
} // namespace cellfront
