#include <cellfront/front/surface_law.h>
#include <cellfront/front/surface_neo_hookean.h>
#include <cellfront/front/surface_skalak.h>

#include <deal.II/base/exceptions.h>


namespace cellfront
{
  namespace front
  {
    std::string
    surface_law_names()
    {
      return "neo-Hookean|Skalak";
    }



    std::shared_ptr<const SurfaceLaw>
    create_surface_law(const std::string &name,
                       const double       shear_modulus,
                       const double       skalak_c)
    {
      if (name == "neo-Hookean")
        return std::make_shared<SurfaceNeoHookean>(shear_modulus);
      if (name == "Skalak")
        return std::make_shared<SurfaceSkalak>(shear_modulus, skalak_c);
      AssertThrow(false,
                  dealii::ExcMessage("unknown surface law '" + name
                                     + "'; known: " + surface_law_names()
                                     + "."));
      return nullptr;
    }
  } // namespace front
} // namespace cellfront
