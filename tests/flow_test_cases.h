// The channels and materials on which tests/momentum_operator.cc and
// tests/matrix_free_rhs.cc compare a matrix-free evaluation with the
// assembled one.
#pragma once

#include <cellfront/flow/material_model.h>

#include <deal.II/base/point.h>

#include <deal.II/distributed/tria.h>

#include <cmath>
#include <string>
#include <vector>

#include "flow_setup.h"

namespace cellfront_tests
{
  namespace flow_cases
  {
    using dealii::Point;
    namespace flow = cellfront::flow;

    inline const char *periodic = R"(subsection boundary conditions
  subsection inlet
    set type = periodic
  end
  subsection outlet
    set type = periodic
  end
end
)";
    // The defaults: Poiseuille inlet, do-nothing outlet.
    inline const char *do_nothing = "";

    // A channel of length 2 and height (and width) 1, the inlet and outlet
    // `sides`, no-slip elsewhere, with the mesh entries `mesh` and the
    // material section `material` (empty: the constant plasma).
    // `extra`: further sections (e.g. the flow solver's).
    inline std::string
    parameters(const char *mesh,
               const char *material,
               const char *sides,
               const char *extra = "")
    {
      return std::string(R"(
subsection units
  set system = dimensionless
end
)") + extra + R"(subsection mesh
  set channel length            = 2
  set channel height            = 1
  set initial global refinement = 0
)" + mesh + "end\n"
             + sides + material;
    }

    inline const char *mesh_2d = "  set coarse cell size = 0.25\n";
    inline const char *mesh_3d
      = "  set channel width = 1\n  set coarse cell size = 0.5\n";

    inline const char *plasma       = "";
    inline const char *functions_2d = R"(
subsection material
  set model = function
  subsection density function
    set Function expression = 1+4*x^2*y
  end
  subsection viscosity function
    set Function expression = 1+x^2+3*y^3
  end
end
)";
    inline const char *functions_3d = R"(
subsection material
  set model = function
  subsection density function
    set Function expression = 1+4*x^2*y+z
  end
  subsection viscosity function
    set Function expression = 1+x^2+y*z
  end
end
)";

    // Rho and mu of a disk of radius 0.3 around `center`: 5 and 10 times
    // the plasma's.
    inline flow::MaterialModel<2>::CellFluids
    add_disk(flow::MaterialModel<2> &material, const Point<2> &center)
    {
      return material.set_cells(
        [center](const flow::MaterialModel<2>::CellIterator &,
                 const std::vector<Point<2>> &points,
                 std::vector<double>         &cell,
                 std::vector<double>         &nucleus) {
          cell.resize(points.size());
          nucleus.assign(points.size(), 0.);
          for (unsigned int q = 0; q < points.size(); ++q)
            cell[q] = points[q].distance(center) < 0.3 ? 1. : 0.;
        },
        5.,
        10.,
        5.,
        10.);
    }

    inline flow::MaterialModel<2>::CellFluids
    with_disk(flow::MaterialModel<2> &material)
    {
      return add_disk(material, Point<2>(0.7, 0.45));
    }

    /// The channel of `setup` on `triangulation`, its middle half refined
    /// once, so that hanging nodes run across it (the periodic sides stay
    /// alike); with `refine_outlet` and an open outlet also the outlet's
    /// lower half, so that hanging nodes lie on it.
    template <int dim>
    void
    make_channel(
      const FlowSetupOf<dim>                            &setup,
      dealii::parallel::distributed::Triangulation<dim> &triangulation,
      const bool                                         refine_outlet)
    {
      setup.mesh.create(triangulation,
                        setup.units,
                        setup.boundary_conditions.periodic_directions(),
                        0);
      const double length = setup.mesh.length(setup.units);
      const bool   open
        = refine_outlet
          && setup.boundary_conditions.periodic_directions().empty();
      for (const auto &cell : triangulation.active_cell_iterators())
        if (cell->is_locally_owned()
            && (std::abs(cell->center()[0] - 0.5 * length) < 0.25 * length
                || (open && cell->center()[0] > 0.85 * length
                    && cell->center()[1]
                         < 0.5 * setup.mesh.height(setup.units))))
          cell->set_refine_flag();
      triangulation.execute_coarsening_and_refinement();
    }
  } // namespace flow_cases
} // namespace cellfront_tests
