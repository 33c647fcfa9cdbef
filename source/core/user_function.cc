#include <cellfront/core/error_message.h>
#include <cellfront/core/user_function.h>

#include <deal.II/lac/vector.h>

#include <cmath>
#include <iostream>
#include <sstream>

namespace cellfront
{
  using namespace dealii;

  namespace
  {
    /// deal.II prints muparser's error details to std::cerr before it
    /// throws; the message of the exception says the same, so keep them
    /// while this guard lives.
    class QuietErrorStream
    {
    public:
      QuietErrorStream()
        : saved(std::cerr.rdbuf(sink.rdbuf()))
      {}
      ~QuietErrorStream()
      {
        std::cerr.rdbuf(saved);
      }

    private:
      std::ostringstream sink;
      std::streambuf    *saved;
    };
  } // namespace

  template <int dim>
  UserFunction<dim>::UserFunction(const std::string &section,
                                  const unsigned int n_components)
    : ParameterAcceptorProxy<Functions::ParsedFunction<dim>>(section,
                                                             n_components)
  {}



  template <int dim>
  std::string
  UserFunction<dim>::path() const
  {
    std::string p = this->get_section_name();
    if (!p.empty() && p[0] == '/')
      p.erase(0, 1);
    return p;
  }



  template <int dim>
  void
  UserFunction<dim>::parse_parameters(ParameterHandler &prm)
  {
    expression = prm.get("Function expression");
    try
      {
        const QuietErrorStream quiet;
        ParameterAcceptorProxy<
          Functions::ParsedFunction<dim>>::parse_parameters(prm);
      }
    catch (const std::exception &e)
      {
        AssertThrow(false,
                    ExcMessage(path() + "/Function expression = '" + expression
                               + "': cannot be parsed (" + error_message(e)
                               + ")."));
      }
  }



  template <int dim>
  void
  UserFunction<dim>::check(const std::vector<Point<dim>> &points,
                           const std::vector<double>     &times,
                           const bool                     positive)
  {
    const double   saved_time = this->get_time();
    Vector<double> values(this->n_components);
    for (const double t : times)
      {
        this->set_time(t);
        for (const auto &p : points)
          {
            std::string problem;
            bool        error = false;
            try
              {
                const QuietErrorStream quiet;
                this->vector_value(p, values);
                for (unsigned int c = 0; c < values.size(); ++c)
                  if (!std::isfinite(values[c]) || (positive && values[c] <= 0))
                    {
                      std::ostringstream s;
                      s << "component " << c << " is " << values[c];
                      problem = s.str();
                      break;
                    }
              }
            catch (const std::exception &e)
              {
                problem = "cannot be evaluated (" + error_message(e) + ")";
                error   = true;
              }
            if (!problem.empty())
              {
                std::ostringstream s;
                s << path() << "/Function expression = '" << expression
                  << "': at x = (" << p << "), t = " << t << " " << problem;
                if (!error)
                  s << "; every value must be "
                    << (positive ? "finite and positive" : "finite");
                s << ".";
                this->set_time(saved_time);
                AssertThrow(false, ExcMessage(s.str()));
              }
          }
      }
    this->set_time(saved_time);
  }

  template class UserFunction<2>;
  template class UserFunction<3>;
} // namespace cellfront
