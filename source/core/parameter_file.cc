#include <cellfront/core/parameter_file.h>

#include <deal.II/base/exceptions.h>

#include <filesystem>
#include <fstream>
#include <regex>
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
           std::ostringstream                 &out,
           std::vector<std::string>           &origins)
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
      unsigned int number = 0;
      for (std::string line; std::getline(in, line);)
        {
          ++number;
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
              expand(included, chain, out, origins);
            }
          else
            {
              out << line << '\n';
              origins.push_back(file.string() + ", line "
                                + std::to_string(number));
            }
        }
      chain.erase(chain.begin());
    }
  } // namespace



  std::string
  read_parameter_file(const std::string        &file,
                      std::vector<std::string> *origins)
  {
    std::vector<std::filesystem::path> chain;
    std::ostringstream                 out;
    std::vector<std::string>           lines_from;
    expand(file, chain, out, lines_from);
    if (origins)
      *origins = lines_from;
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



namespace cellfront
{
  std::string
  describe_parameter_error(const std::string              &text,
                           const std::vector<std::string> &origins,
                           const std::string              &message)
  {
    std::smatch where;
    if (!std::regex_search(message,
                           where,
                           std::regex("Line <([0-9]+)> of file <[^>]*>: *")))
      return message;
    const unsigned int line_number = std::stoul(where[1].str());
    // The subsection path at that line of the expanded text.
    std::vector<std::string> path;
    std::istringstream       lines(text);
    std::string              line;
    for (unsigned int n = 1; n < line_number && std::getline(lines, line); ++n)
      {
        line = line.substr(0, line.find('#'));
        std::istringstream words(line);
        std::string        word;
        words >> word;
        if (word == "subsection")
          {
            std::string name;
            std::getline(words, name);
            name.erase(0, name.find_first_not_of(" \t"));
            name.erase(name.find_last_not_of(" \t\r") + 1);
            path.push_back(name);
          }
        else if (word == "end" && !path.empty())
          path.pop_back();
      }
    std::string section;
    for (const auto &p : path)
      section += p + "/";
    const std::string origin
      = line_number >= 1 && line_number <= origins.size() ?
          origins[line_number - 1] :
          "line " + std::to_string(line_number);
    const std::string rest = where.suffix().str();
    std::smatch       entry;
    if (std::regex_match(
          rest,
          entry,
          std::regex("The entry value (.*) for the entry named (.*) does not "
                     "match the given pattern: (.*)")))
      {
        std::string value = entry[1].str();
        value.erase(0, value.find_first_not_of(" \t"));
        value.erase(value.find_last_not_of(" \t") + 1);
        return section + entry[2].str() + " = '" + value
               + "': the allowed values are " + entry[3].str() + " (" + origin
               + ").";
      }
    return (section.empty() ?
              std::string("at the top level") :
              "in subsection " + section.substr(0, section.size() - 1))
           + " (" + origin + "): " + rest;
  }
} // namespace cellfront
