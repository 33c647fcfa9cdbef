#pragma once

#include <cellfront/adhesion/bond_kinetics.h>
#include <cellfront/adhesion/ligand_wall.h>
#include <cellfront/adhesion/microvilli.h>
#include <cellfront/front/cell_population.h>
#include <cellfront/front/surface_cell.h>

#include <deal.II/base/tensor.h>

#include <memory>
#include <vector>

namespace cellfront
{
  namespace adhesion
  {
    /**
     * The adhesion of a scene's cells: the ligand wall, the bond kinetics,
     * and the microvilli of every cell membrane. Marker vectors run over all
     * fronts in the order of front::membrane_forces() in 2D (nuclei carry
     * no microvilli), front::all_vertices() in 3D.
     */
    template <int dim>
    class CellAdhesion
    {
    public:
      /// The cells of a scene: Cell<2> with polyline fronts, or SurfaceCell.
      using Cells = front::CellsOf<dim>;

      CellAdhesion(const Cells              &cells,
                   const AdhesionParameters &parameters,
                   const double              channel_height_m,
                   const Units              &units);
      // The microvilli refer to the kinetics and the wall held here.
      CellAdhesion(const CellAdhesion &) = delete;
      CellAdhesion &
      operator=(const CellAdhesion &)
        = delete;

      /// Add the bond forces (solver units, per unit depth in 2D) to marker
      /// forces.
      void
      add_forces(const Cells                         &cells,
                 std::vector<dealii::Tensor<1, dim>> &forces) const;

      /// The bonds of cell `cell` as springs on its membrane's markers
      /// (Microvilli::add_springs()).
      std::vector<front::PointSpring<dim>>
      springs(const Cells &cells, const unsigned int cell) const
      {
        std::vector<front::PointSpring<dim>> s;
        microvilli[cell].add_springs(cells[cell].membrane, s);
        return s;
      }

      /// The largest eigenvalue of any bonded cluster's stiffness (solver
      /// units, per unit depth in 2D; 0 without bonds): what limits an
      /// explicit time step through the bonds.
      double
      stiffest_bond(const Cells &cells) const;

      /// Evolve the bonds over dt (solver units) at the current membrane
      /// positions: break, then form.
      void
      advance(const Cells &cells, const double dt);

      /// The state of every cell's microvilli.
      std::vector<MicrovilliSummary>
      summaries(const Cells &cells) const;

      /// The bonds, to go back to (a step is being retried).
      using State = std::vector<Microvilli<dim>>;
      State
      save() const
      {
        return microvilli;
      }
      void
      restore(const State &saved)
      {
        // Copy, then swap: the microvilli hold references, so they are not
        // assignable.
        State copy(saved);
        microvilli.swap(copy);
        ++state_version;
      }

      /// Changes whenever the bonds change (for caches of forces).
      unsigned long
      version() const
      {
        return state_version;
      }

      /// Read or write the microvilli and their bonds (checkpoints:
      /// cellfront/core/archive.h).
      template <class Archive>
      void
      serialize(Archive &ar)
      {
        for (auto &m : microvilli)
          ar(m);
        if (Archive::is_loading)
          ++state_version;
      }

    private:
      BondKinetics                     kinetics;
      std::unique_ptr<LigandWall<dim>> wall;
      std::vector<Microvilli<dim>>     microvilli;
      unsigned long                    state_version = 0;
    };
  } // namespace adhesion
} // namespace cellfront
