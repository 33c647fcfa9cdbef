#pragma once

#include <deal.II/base/exceptions.h>

#include <string>
#include <type_traits>

namespace cellfront
{
  namespace flow
  {
    /**
     * f(std::integral_constant<int, degree>()) for a degree known at run
     * time: the matrix-free kernels are compiled for each degree from
     * min_degree to max_degree. Throws, naming `what`, for any other.
     */
    template <int min_degree, int max_degree, typename F>
    void
    dispatch_degree(const unsigned int degree, const F &f, const char *what)
    {
      if constexpr (min_degree <= max_degree)
        {
          if (degree == min_degree)
            f(std::integral_constant<int, min_degree>());
          else
            dispatch_degree<min_degree + 1, max_degree>(degree, f, what);
        }
      else
        AssertThrow(false,
                    dealii::ExcMessage(std::string(what) + ": velocity degree "
                                       + std::to_string(degree)
                                       + " is not compiled (the kernels are "
                                         "compiled for a fixed range)."));
    }
  } // namespace flow
} // namespace cellfront
