#pragma once

#include <cellfront/front/surface_bending.h>
#include <cellfront/front/surface_law.h>
#include <cellfront/front/triangulated_surface.h>
#include <cellfront/front/work_share.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <memory>
#include <optional>
#include <type_traits>
#include <vector>

namespace cellfront
{
  namespace front
  {
    /**
     * One closed elastic membrane in 3D: a triangulated surface whose
     * vertices are markers, its reference state and law, its bending
     * rigidity (null: none, nothing is computed), and the volume it keeps
     * and the area it had at the start. Solver units.
     */
    struct ElasticSurface
    {
      TriangulatedSurface                     membrane;
      std::shared_ptr<const SurfaceReference> reference;
      std::shared_ptr<const SurfaceLaw>       law;
      std::shared_ptr<const SurfaceBending>   bending;
      double                                  reference_volume = 0.;
      double                                  reference_area   = 0.;
    };

    /**
     * One cell in 3D: the elastic membrane it is, around its cytoplasm, and
     * optionally a nucleus with a membrane of its own: the 3D counterpart
     * of Cell<2>.
     */
    struct SurfaceCell : ElasticSurface
    {
      std::optional<ElasticSurface> nucleus;
    };

    /// A membrane whose reference state is `membrane` as it is now, with
    /// bending rigidity `kappa` (0: no bending).
    ElasticSurface
    make_elastic_surface(TriangulatedSurface               membrane,
                         std::shared_ptr<const SurfaceLaw> law,
                         const double                      kappa = 0.);

    /// A cell without a nucleus, its membrane as make_elastic_surface().
    SurfaceCell
    make_surface_cell(TriangulatedSurface               membrane,
                      std::shared_ptr<const SurfaceLaw> law,
                      const double                      kappa = 0.);

    /// Call visit(surface) for every membrane of the cells (ElasticSurface,
    /// const or not as the cells are), in the order of every marker vector
    /// of the 3D fronts: membrane, then nucleus, cell by cell (as 2D's
    /// for_each_front).
    template <typename Cells, typename Visitor>
    void
    for_each_surface(Cells &cells, Visitor visit)
    {
      for (auto &cell : cells)
        {
          visit(static_cast<std::conditional_t<std::is_const_v<Cells>,
                                               const ElasticSurface &,
                                               ElasticSurface &>>(cell));
          if (cell.nucleus)
            visit(*cell.nucleus);
        }
    }

    /// The vertices of all membranes, concatenated in the order of
    /// for_each_surface(): the order of every marker vector of the 3D
    /// fronts.
    std::vector<dealii::Point<3>>
    all_vertices(const std::vector<SurfaceCell> &cells);

    /// The elastic (and bending) forces on the fluid at every vertex of all
    /// membranes, nuclei's too (concatenated as all_vertices()), from the
    /// triangles and hinges of `share` of every membrane (default: all; the
    /// shares of all parts sum to the whole).
    std::vector<dealii::Tensor<1, 3>>
    surface_forces(const std::vector<SurfaceCell> &cells,
                   const WorkShare                &share = {});

    /// The membranes' elastic energy (nuclei's too), sum over surfaces and
    /// triangles of A0 W(I1, J), plus their bending energy.
    double
    surface_energy(const std::vector<SurfaceCell> &cells);

    /**
     * The largest d tau_k / d lambda_k (each principal tension against its
     * own stretch, the other held) over all triangles at their current
     * stretches, in solver units: the 3D counterpart of the 2D fronts'
     * max dT/deps, which bounds an explicit time step. At rest it is
     * K + G_s (4 G_s for the neo-Hookean law). Over the triangles of
     * `share` (default: all).
     */
    double
    stiffest_triangle(const ElasticSurface &surface,
                      const WorkShare      &share = {});
  } // namespace front
} // namespace cellfront
