#pragma once

#include <deal.II/base/parameter_acceptor.h>
#include <deal.II/base/parsed_function.h>
#include <deal.II/base/point.h>

#include <string>
#include <vector>

namespace cellfront
{
  /**
   * A function of the parameter file: deal.II's ParsedFunction in its own
   * subsection, which names that subsection in its errors. A muparser error
   * while the expression is parsed, and (in check()) an error or a value
   * that is not finite at one of a few points, are reported as
   * "SUBSECTION/Function expression = 'EXPRESSION': REASON".
   */
  template <int dim>
  class UserFunction : public dealii::ParameterAcceptorProxy<
                         dealii::Functions::ParsedFunction<dim>>
  {
  public:
    UserFunction(const std::string &section, const unsigned int n_components);

    void
    parse_parameters(dealii::ParameterHandler &prm) override;

    /// Evaluate every component at the points (the file's units) at each
    /// time; throw, naming this function, on an evaluation error or a value
    /// that is not finite. With `positive`, values must also be > 0. The
    /// function's time is restored afterwards.
    void
    check(const std::vector<dealii::Point<dim>> &points,
          const std::vector<double>             &times,
          const bool                             positive = false);

    /// The subsection path without the leading '/', e.g. "body force".
    std::string
    path() const;

  private:
    std::string expression;
  };
} // namespace cellfront
