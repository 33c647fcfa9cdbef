#pragma once

#include <memory>
#include <string>

namespace cellfront
{
  namespace coupling
  {
    /**
     * A one-dimensional regularized delta function delta_h(r) of width
     * parameter h: it integrates to 1 over the real line and vanishes for
     * |r| >= support(h). DeltaCoupling<dim> uses the tensor product
     * D(x) = prod_d delta_h(x_d).
     *
     * Implementations (one header each, each with its properties) and their
     * names in the parameter file: "cosine" (cosine_kernel.h, the default),
     * "peskin 4-point" (peskin_kernel.h), "roma 3-point" (roma_kernel.h).
     * Use create_delta_kernel() to get one by name. A new kernel: a final
     * class, listed in create_delta_kernel() and delta_kernel_names(), and in
     * the dispatch of DeltaCoupling::reinit_regularized(), which then inlines
     * its value() (otherwise it costs a virtual call per evaluation there,
     * about 10% more instructions in reinit()).
     */
    class DeltaKernel
    {
    public:
      virtual ~DeltaKernel() = default;

      /// delta_h(r).
      virtual double
      value(const double r, const double h) const = 0;

      /// The half-width of the support: delta_h(r) = 0 for |r| >= support(h).
      virtual double
      support(const double h) const = 0;

      /// The name create_delta_kernel() knows the kernel by.
      virtual std::string
      name() const = 0;
    };

    /// The kernel of this name, one of delta_kernel_names(); throws an
    /// exception listing the valid names otherwise.
    std::shared_ptr<const DeltaKernel>
    create_delta_kernel(const std::string &name);

    /// The valid kernel names separated by '|', for a Patterns::Selection:
    /// "cosine|peskin 4-point|roma 3-point".
    std::string
    delta_kernel_names();
  } // namespace coupling
} // namespace cellfront
