#pragma once

#include <cellfront/adhesion/bond_kinetics.h>
#include <cellfront/adhesion/ligand_wall.h>
#include <cellfront/adhesion/microvilli.h>
#include <cellfront/front/cell_population.h>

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
     * fronts in the order of front::membrane_forces() (nuclei carry no
     * microvilli).
     */
    template <int dim>
    class CellAdhesion
    {
    public:
      CellAdhesion(const std::vector<front::Cell<dim>> &cells,
                   const AdhesionParameters            &parameters,
                   const double                         channel_height_m,
                   const Units                         &units);
      // The microvilli refer to the kinetics and the wall held here.
      CellAdhesion(const CellAdhesion &) = delete;
      CellAdhesion &
      operator=(const CellAdhesion &)
        = delete;

      /// Add the bond forces (per unit depth, solver units) to marker forces.
      void
      add_forces(const std::vector<front::Cell<dim>> &cells,
                 std::vector<dealii::Tensor<1, dim>> &forces) const;

      /// The bonds of cell `cell` as springs on its membrane's markers
      /// (Microvilli::add_springs()).
      std::vector<front::PointSpring<dim>>
      springs(const std::vector<front::Cell<dim>> &cells,
              const unsigned int                   cell) const
      {
        std::vector<front::PointSpring<dim>> s;
        microvilli[cell].add_springs(cells[cell].membrane, s);
        return s;
      }

      /// The largest eigenvalue of any bonded cluster's stiffness (per unit
      /// depth, solver units; 0 without bonds): what limits an explicit
      /// time step through the bonds.
      double
      stiffest_bond(const std::vector<front::Cell<dim>> &cells) const;

      /// Evolve the bonds over dt (solver units) at the current membrane
      /// positions: break, then form.
      void
      advance(const std::vector<front::Cell<dim>> &cells, const double dt);

      /// The state of every cell's microvilli.
      std::vector<MicrovilliSummary>
      summaries(const std::vector<front::Cell<dim>> &cells) const;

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
