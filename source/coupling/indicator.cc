#include <cellfront/coupling/distance_indicator.h>
#include <cellfront/coupling/indicator.h>
#include <cellfront/coupling/poisson_indicator.h>

#include <deal.II/base/exceptions.h>

namespace cellfront
{
  namespace coupling
  {
    std::string
    indicator_names()
    {
      return "smoothed distance|sharp distance|poisson";
    }



    template <int dim>
    std::unique_ptr<Indicator<dim>>
    create_indicator(const std::string &name, const IndicatorSetup<dim> &setup)
    {
      if (name == "smoothed distance")
        return std::make_unique<DistanceIndicator<dim>>(*setup.triangulation,
                                                        setup.support_radius);
      if (name == "sharp distance")
        return std::make_unique<DistanceIndicator<dim>>(*setup.triangulation,
                                                        0.);
      if (name == "poisson")
        return std::make_unique<PoissonIndicator<dim>>(setup);
      AssertThrow(false,
                  dealii::ExcMessage("front coupling/indicator: unknown '"
                                     + name + "'; the choices are "
                                     + indicator_names() + "."));
      return nullptr;
    }

    template std::unique_ptr<Indicator<2>>
    create_indicator(const std::string &, const IndicatorSetup<2> &);
    template std::unique_ptr<Indicator<3>>
    create_indicator(const std::string &, const IndicatorSetup<3> &);
  } // namespace coupling
} // namespace cellfront
