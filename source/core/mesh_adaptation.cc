#include <cellfront/core/error_message.h>
#include <cellfront/core/mesh_adaptation.h>

#include <deal.II/distributed/grid_refinement.h>

namespace cellfront
{
  using namespace dealii;

  MeshAdaptation::MeshAdaptation()
    : ParameterAcceptor("/mesh adaptation")
  {
    add_parameter("type",
                  type,
                  "none: the mesh stays as built. kelly: adapt to Kelly's "
                  "indicator of the velocity every 'interval' steps. front "
                  "band: the finest level (maximum level) around every "
                  "front, wide enough for the whole kernel support plus "
                  "'front coupling/band margin' cells, coarsening to the "
                  "minimum level elsewhere; rebuilt whenever a marker has "
                  "moved half the margin.",
                  this->prm,
                  Patterns::Selection("none|kelly|front band"));
    add_parameter("interval",
                  interval,
                  "Adapt every this many time steps.",
                  this->prm,
                  Patterns::Integer(1));
    add_parameter("minimum level",
                  minimum_level,
                  "Coarsest level allowed.",
                  this->prm,
                  Patterns::Integer(0, 30));
    add_parameter("maximum level",
                  maximum_level,
                  "Finest level allowed (see 'maximum estimated dofs').",
                  this->prm,
                  Patterns::Integer(0, 30));
    add_parameter(
      "contact levels",
      contact_levels,
      "With type = front band and an adhesion/ligand wall: this many levels "
      "beyond the maximum level in the contact zone, the band's cells within "
      "'contact height' of the ligand wall and of a membrane marker that is "
      "itself within 'contact height' of it: the gap under an adhering cell "
      "and its bonded microvilli, thinner than the band's cells. The "
      "kernel's width and the membranes' and bonds' time-step bounds keep "
      "the band's finest cells; only the CFL bound sees the zone's. 0: no "
      "zone.",
      this->prm,
      Patterns::Integer(0, 8));
    add_parameter("contact height",
                  contact_height,
                  "Height of the contact zone above the ligand wall [um or "
                  "-] (see 'contact levels').",
                  this->prm,
                  Patterns::Double(0));
    add_parameter(
      "front cell weight",
      front_cell_weight,
      "With type = front band on several ranks: a cell within the kernel's "
      "support of a front counts as this many cells when the mesh is "
      "partitioned, for the front's work there (the kernel's sums, the "
      "material indicator's distances) that the other cells do not have. "
      "1: every cell counts once. The partition changes the answer only by "
      "the solvers' tolerance (doc/benchmarks/momentum_multigrid.md, 'The "
      "partition').",
      this->prm,
      Patterns::Double(1, 100));
    add_parameter("refine fraction",
                  refine_fraction,
                  "Fraction of the indicator's total to refine.",
                  this->prm,
                  Patterns::Double(0, 1));
    add_parameter("coarsen fraction",
                  coarsen_fraction,
                  "Fraction of the indicator's total to coarsen.",
                  this->prm,
                  Patterns::Double(0, 1));

    add_parameter(
      "maximum estimated dofs",
      maximum_estimated_dofs,
      "Before the mesh is built, its degrees of freedom (velocity and "
      "pressure) are estimated from the refinement levels: with type none, "
      "the whole channel at the initial global refinement (plus the "
      "pre-refinement box and the cycles of a space convergence study); "
      "with kelly, the whole channel at the maximum level; with front band, "
      "the channel at the minimum level plus a band of the maximum level "
      "along every front, plus the contact zone's cells. A scene above this limit is refused (a maximum "
      "level of 25 would otherwise allocate without bound); raise it for a "
      "machine with the memory (about 1-2 kB per dof).",
      this->prm,
      Patterns::Double(1));
    parse_parameters_call_back.connect([this]() {
      AssertThrow(minimum_level <= maximum_level,
                  ExcMessage("mesh adaptation/minimum level ("
                             + std::to_string(minimum_level)
                             + ") must not exceed maximum level ("
                             + std::to_string(maximum_level) + ")."));
      AssertThrow(contact_levels == 0 || front_band(),
                  ExcMessage("mesh adaptation/contact levels = '"
                             + std::to_string(contact_levels)
                             + "': needs type = front band (the zone refines "
                               "the band), not '"
                             + type + "'."));
      AssertThrow(contact_levels == 0
                    || (contact_height > 0 && std::isfinite(contact_height)),
                  ExcMessage("mesh adaptation/contact height = '"
                             + value_text(contact_height)
                             + "': the allowed range is (0, inf) with "
                               "contact levels > 0."));
      AssertThrow(maximum_level + contact_levels <= 30,
                  ExcMessage("mesh adaptation/contact levels = '"
                             + std::to_string(contact_levels)
                             + "': maximum level + contact levels must not "
                               "exceed 30."));
      AssertThrow(refine_fraction + coarsen_fraction <= 1.,
                  ExcMessage("mesh adaptation/refine fraction + coarsen "
                             "fraction must not exceed 1."));
    });
  }



  template <int dim>
  void
  MeshAdaptation::mark_cells(parallel::distributed::Triangulation<dim> &tria,
                             const Vector<float> &indicators) const
  {
    parallel::distributed::GridRefinement::refine_and_coarsen_fixed_fraction(
      tria,
      indicators,
      refine_fraction,
      coarsen_fraction);
    for (const auto &cell : tria.active_cell_iterators())
      if (cell->is_locally_owned())
        {
          if (cell->level() >= static_cast<int>(maximum_level))
            cell->clear_refine_flag();
          if (cell->level() <= static_cast<int>(minimum_level))
            cell->clear_coarsen_flag();
        }
  }

  template void
  MeshAdaptation::mark_cells<2>(parallel::distributed::Triangulation<2> &,
                                const Vector<float> &) const;
  template void
  MeshAdaptation::mark_cells<3>(parallel::distributed::Triangulation<3> &,
                                const Vector<float> &) const;
} // namespace cellfront
