#include <cellfront/coupling/cosine_kernel.h>
#include <cellfront/coupling/delta_kernel.h>
#include <cellfront/coupling/peskin_kernel.h>
#include <cellfront/coupling/roma_kernel.h>

#include <deal.II/base/exceptions.h>

namespace cellfront
{
  namespace coupling
  {
    std::shared_ptr<const DeltaKernel>
    create_delta_kernel(const std::string &name)
    {
      if (name == "cosine")
        return std::make_shared<const CosineKernel>();
      if (name == "peskin 4-point")
        return std::make_shared<const Peskin4PointKernel>();
      if (name == "roma 3-point")
        return std::make_shared<const Roma3PointKernel>();
      AssertThrow(false,
                  dealii::ExcMessage("Unknown delta kernel '" + name
                                     + "'; the valid names are "
                                     + delta_kernel_names() + "."));
      return nullptr;
    }



    std::string
    delta_kernel_names()
    {
      return "cosine|peskin 4-point|roma 3-point";
    }
  } // namespace coupling
} // namespace cellfront
