#include <cellfront/adhesion/cell_adhesion.h>

#include <deal.II/base/symmetric_tensor.h>

#include <algorithm>

namespace cellfront
{
  namespace adhesion
  {
    using namespace dealii;

    template <int dim>
    CellAdhesion<dim>::CellAdhesion(const std::vector<front::Cell<dim>> &cells,
                                    const AdhesionParameters &parameters,
                                    const double              channel_height_m,
                                    const Units              &units)
      : kinetics(parameters.bond_parameters())
      , wall(create_ligand_wall<dim>(parameters.ligand_wall, channel_height_m))
    {
      for (const auto &c : cells)
        microvilli.emplace_back(c.membrane,
                                parameters.n_microvilli,
                                parameters.depth_spacing_um * 1e-6,
                                kinetics,
                                *wall,
                                units);
    }



    template <int dim>
    void
    CellAdhesion<dim>::add_forces(const std::vector<front::Cell<dim>> &cells,
                                  std::vector<Tensor<1, dim>> &forces) const
    {
      unsigned int offset = 0;
      for (unsigned int i = 0; i < microvilli.size(); ++i)
        {
          AssertIndexRange(offset + cells[i].membrane.n_markers(),
                           forces.size() + 1);
          microvilli[i].add_forces(cells[i].membrane, &forces[offset]);
          offset += cells[i].membrane.n_markers();
          if (cells[i].nucleus)
            offset += cells[i].nucleus->n_markers();
        }
    }



    template <int dim>
    double
    CellAdhesion<dim>::stiffest_bond(
      const std::vector<front::Cell<dim>> &cells) const
    {
      double stiffest = 0;
      for (unsigned int i = 0; i < microvilli.size(); ++i)
        for (const auto &spring : springs(cells, i))
          stiffest = std::max(stiffest,
                              eigenvalues(
                                SymmetricTensor<2, dim>(spring.stiffness))[0]);
      return stiffest;
    }



    template <int dim>
    void
    CellAdhesion<dim>::advance(const std::vector<front::Cell<dim>> &cells,
                               const double                         dt)
    {
      for (unsigned int i = 0; i < microvilli.size(); ++i)
        microvilli[i].advance(cells[i].membrane, dt);
      ++state_version;
    }



    template <int dim>
    std::vector<MicrovilliSummary>
    CellAdhesion<dim>::summaries(
      const std::vector<front::Cell<dim>> &cells) const
    {
      std::vector<MicrovilliSummary> s;
      for (unsigned int i = 0; i < microvilli.size(); ++i)
        s.push_back(microvilli[i].summary(cells[i].membrane));
      return s;
    }

    template class CellAdhesion<2>;
  } // namespace adhesion
} // namespace cellfront
