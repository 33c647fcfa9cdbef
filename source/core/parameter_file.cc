#include <cellfront/core/parameter_file.h>

#include <deal.II/base/exceptions.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

namespace cellfront
{
  namespace
  {
    constexpr unsigned int maximum_depth = 16;

    void
    expand(const std::filesystem::path        &file,
           std::vector<std::filesystem::path> &chain,
           std::ostringstream                 &out)
    {
      using dealii::ExcMessage;
      std::error_code             error;
      const std::filesystem::path canonical
        = std::filesystem::weakly_canonical(file, error);
      std::string where;
      for (const auto &f : chain)
        where += " <- " + f.string();
      for (const auto &f : chain)
        AssertThrow(f != canonical,
                    ExcMessage("parameter file '" + file.string()
                               + "' includes itself (include cycle: "
                               + canonical.string() + where + ")."));
      AssertThrow(chain.size() < maximum_depth,
                  ExcMessage("parameter files nest deeper than "
                             + std::to_string(maximum_depth) + " includes at '"
                             + file.string() + "'."));
      std::ifstream in(file);
      AssertThrow(in.good(),
                  ExcMessage(
                    "cannot read the parameter file '" + file.string() + "'"
                    + (where.empty() ? "" :
                                       " (included by" + where.substr(3) + ")")
                    + "."));
      chain.insert(chain.begin(), canonical);
      for (std::string line; std::getline(in, line);)
        {
          const auto first = line.find_first_not_of(" \t");
          if (first != std::string::npos
              && line.compare(first, 8, "include ") == 0)
            {
              std::string name = line.substr(first + 8);
              name             = name.substr(0, name.find('#'));
              name.erase(0, name.find_first_not_of(" \t"));
              name.erase(name.find_last_not_of(" \t\r") + 1);
              std::filesystem::path included(name);
              if (included.is_relative())
                included = file.parent_path() / included;
              expand(included, chain, out);
            }
          else
            out << line << '\n';
        }
      chain.erase(chain.begin());
    }
  } // namespace



  std::string
  read_parameter_file(const std::string &file)
  {
    std::vector<std::filesystem::path> chain;
    std::ostringstream                 out;
    expand(file, chain, out);
    const std::string text = out.str();

    std::istringstream lines(text);
    bool               sets_something = false;
    for (std::string line; std::getline(lines, line) && !sets_something;)
      {
        const auto first = line.find_first_not_of(" \t");
        sets_something
          = first != std::string::npos && line.compare(first, 4, "set ") == 0;
      }
    AssertThrow(sets_something,
                dealii::ExcMessage(
                  "the parameter file '" + file
                  + "' sets no parameter; a scene must set at least one "
                    "(cellfront --print-parameters lists them with their "
                    "defaults)."));
    return text;
  }
} // namespace cellfront
