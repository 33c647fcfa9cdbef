#pragma once

#include <string>

namespace cellfront
{
  /**
   * The text of a parameter file with every `include FILE` line replaced by
   * the (expanded) text of FILE. A relative FILE is found from the folder of
   * the file that includes it, not from the working directory, so a scene
   * that includes another runs from anywhere. Throws, naming the files, on
   * an unreadable file, an include cycle, nesting deeper than 16, or a file
   * that sets no parameter (it would silently run the built-in defaults).
   */
  std::string
  read_parameter_file(const std::string &file);
} // namespace cellfront
