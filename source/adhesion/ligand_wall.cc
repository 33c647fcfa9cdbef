#include <cellfront/adhesion/ligand_wall.h>

#include <deal.II/base/exceptions.h>

namespace cellfront
{
  namespace adhesion
  {
    using namespace dealii;

    template <int dim>
    PlaneLigandWall<dim>::PlaneLigandWall(const Point<dim>     &origin,
                                          const Tensor<1, dim> &normal)
      : origin(origin)
      , unit_normal(normal / normal.norm())
    {
      // Coordinates run along x: the wall must contain that direction.
      Assert(std::abs(unit_normal[0]) < 1e-12, ExcNotImplemented());
    }



    std::string
    ligand_wall_names()
    {
      return "none|bottom|top";
    }



    template <int dim>
    std::unique_ptr<LigandWall<dim>>
    create_ligand_wall(const std::string &name, const double channel_height)
    {
      Tensor<1, dim> up;
      up[1] = 1.;
      if (name == "bottom")
        return std::make_unique<PlaneLigandWall<dim>>(Point<dim>(), up);
      if (name == "top")
        {
          Point<dim> origin;
          origin[1] = channel_height;
          return std::make_unique<PlaneLigandWall<dim>>(origin, -up);
        }
      AssertThrow(false,
                  ExcMessage("adhesion/ligand wall: no wall named '" + name
                             + "'; the choices are " + ligand_wall_names()
                             + "."));
      return nullptr;
    }

    template class PlaneLigandWall<2>;
    template class PlaneLigandWall<3>;
    template std::unique_ptr<LigandWall<2>>
    create_ligand_wall(const std::string &, const double);
    template std::unique_ptr<LigandWall<3>>
    create_ligand_wall(const std::string &, const double);
  } // namespace adhesion
} // namespace cellfront
