#include <cellfront/adhesion/cell_adhesion.h>

#include <deal.II/base/symmetric_tensor.h>

#include <algorithm>
#include <cmath>

namespace cellfront
{
  namespace adhesion
  {
    using namespace dealii;

    template <int dim>
    CellAdhesion<dim>::CellAdhesion(const Cells              &cells,
                                    const AdhesionParameters &parameters,
                                    const double              channel_height_m,
                                    const Units              &units)
      : kinetics(parameters.bond_parameters())
      , wall(create_ligand_wall<dim>(parameters.ligand_wall, channel_height_m))
    {
      for (const auto &c : cells)
        {
          unsigned int n = parameters.n_microvilli;
          if constexpr (dim == 3)
            if (parameters.microvillus_density > 0)
              n = std::max<long>(
                1,
                std::lround(parameters.microvillus_density * c.reference_area
                            * units.length_scale * units.length_scale));
          microvilli.emplace_back(c.membrane,
                                  n,
                                  parameters.depth_spacing_um * 1e-6,
                                  kinetics,
                                  *wall,
                                  units,
                                  parameters.load_radius_um * 1e-6,
                                  parameters.lattice_rotation_deg * M_PI
                                    / 180.);
        }
    }



    template <int dim>
    void
    CellAdhesion<dim>::add_forces(const Cells                 &cells,
                                  std::vector<Tensor<1, dim>> &forces) const
    {
      unsigned int offset = 0;
      for (unsigned int i = 0; i < microvilli.size(); ++i)
        {
          AssertIndexRange(offset + cells[i].membrane.n_markers(),
                           forces.size() + 1);
          microvilli[i].add_forces(cells[i].membrane, &forces[offset]);
          if constexpr (dim == 2)
            {
              offset += cells[i].membrane.n_markers();
              if (cells[i].nucleus)
                offset += cells[i].nucleus->n_markers();
            }
          else
            {
              offset += cells[i].membrane.n_vertices();
              if (cells[i].nucleus)
                offset += cells[i].nucleus->membrane.n_vertices();
            }
        }
    }



    template <int dim>
    double
    CellAdhesion<dim>::stiffest_bond(const Cells &cells) const
    {
      double stiffest = 0;
      for (unsigned int i = 0; i < microvilli.size(); ++i)
        stiffest
          = std::max(stiffest, microvilli[i].stiffest(cells[i].membrane));
      return stiffest;
    }



    template <int dim>
    void
    CellAdhesion<dim>::advance(const Cells &cells, const double dt)
    {
      for (unsigned int i = 0; i < microvilli.size(); ++i)
        microvilli[i].advance(cells[i].membrane, dt);
      ++state_version;
    }



    template <int dim>
    std::vector<MicrovilliSummary>
    CellAdhesion<dim>::summaries(const Cells &cells) const
    {
      std::vector<MicrovilliSummary> s;
      for (unsigned int i = 0; i < microvilli.size(); ++i)
        s.push_back(microvilli[i].summary(cells[i].membrane));
      return s;
    }

    template class CellAdhesion<2>;
    template class CellAdhesion<3>;
  } // namespace adhesion
} // namespace cellfront
