#pragma once

#include <deal.II/base/parameter_acceptor.h>

#include <deal.II/lac/vector.h>

#include <deal.II/distributed/tria.h>

#include <string>

namespace cellfront
{
  /**
   * When and how the mesh adapts. 'kelly': Kelly's jump indicator of the
   * velocity gradient, fixed-fraction marking, levels kept within
   * [minimum level, maximum level]. (The front's band criterion joins with
   * the front.)
   */
  class MeshAdaptation : public dealii::ParameterAcceptor
  {
  public:
    MeshAdaptation();

    bool
    enabled() const
    {
      return type != "none";
    }

    bool
    front_band() const
    {
      return type == "front band";
    }

    /// True when the Kelly indicator should adapt the mesh after `step`.
    bool
    due(const unsigned int step) const
    {
      return type == "kelly" && interval > 0 && step % interval == 0;
    }

    /// Flag cells of `tria` from the indicators (locally owned cells).
    template <int dim>
    void
    mark_cells(dealii::parallel::distributed::Triangulation<dim> &tria,
               const dealii::Vector<float> &indicators) const;

    std::string  type             = "none";
    unsigned int interval         = 10;
    unsigned int minimum_level    = 0;
    unsigned int maximum_level    = 6;
    double       refine_fraction  = 0.3;
    double       coarsen_fraction = 0.05;
    /// With a front band: levels beyond the maximum level in the contact
    /// zone under a cell on the ligand wall, and the zone's height (the
    /// file's length unit).
    unsigned int contact_levels = 0;
    double       contact_height = 1.;
    /// With a front band: in the partition over ranks, a cell within the
    /// kernel's support of a front counts as this many cells.
    double front_cell_weight = 1.;
    /// Refuse a scene whose mesh, estimated from its levels before it is
    /// built, would have more degrees of freedom than this.
    double maximum_estimated_dofs = 1e7;
  };
} // namespace cellfront
