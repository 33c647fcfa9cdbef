// cellfront: front-tracking simulation of cell adhesion and detachment in
// microfluidic channels. Usage: cellfront scene.prm | --resume FOLDER
// [scene.prm] | --print-parameters.

#include <cellfront/core/checkpoint.h>
#include <cellfront/core/error_message.h>
#include <cellfront/core/parameter_file.h>
#include <cellfront/scene/scene.h>

#include <deal.II/base/mpi.h>
#include <deal.II/base/parameter_acceptor.h>

#include <iostream>
#include <sstream>
#include <string>
#include <vector>

namespace
{
  void
  print_usage()
  {
    std::cout
      << "usage: cellfront SCENE.prm\n"
         "       cellfront --resume FOLDER [SCENE.prm]   continue a run from "
         "its checkpoint\n"
         "                 (the parameters kept in FOLDER, or SCENE.prm)\n"
         "       cellfront --print-parameters   every parameter with its "
         "documentation and default\n"
         "Run in parallel with: mpirun -np N cellfront SCENE.prm\n";
  }
} // namespace

int
main(int argc, char **argv)
{
  using namespace dealii;
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const bool root = Utilities::MPI::this_mpi_process(MPI_COMM_WORLD) == 0;

  std::vector<std::string> args(argv + 1, argv + argc);
  std::string              resume;
  if (args.size() >= 2 && args[0] == "--resume")
    {
      resume = args[1];
      args.erase(args.begin(), args.begin() + 2);
      if (args.empty())
        args.push_back(resume + "/parameters.prm");
    }
  if (args.size() != 1 || args[0] == "--help" || args[0] == "-h"
      || args[0] == "--resume")
    {
      if (root)
        print_usage();
      return args.size() == 1 && args[0] != "--resume" ? 0 : 1;
    }

  try
    {
      cellfront::scene::Scene<2> problem(MPI_COMM_WORLD);
      if (args[0] == "--print-parameters")
        {
          ParameterAcceptor::declare_all_parameters();
          if (root)
            ParameterAcceptor::prm.print_parameters(std::cout,
                                                    ParameterHandler::PRM);
          return 0;
        }
      if (!resume.empty())
        {
          // A run killed between the two renames of a checkpoint left its
          // parameters in FOLDER.previous.
          const std::string folder = cellfront::checkpoint::find(resume);
          if (args[0] == resume + "/parameters.prm")
            args[0] = folder + "/parameters.prm";
          problem.resume_from(resume);
        }
      // Includes are resolved from the including file's folder.
      std::vector<std::string> origins;
      const std::string        text
        = cellfront::read_parameter_file(args[0], &origins);
      try
        {
          std::istringstream input(text);
          ParameterAcceptor::initialize(input);
        }
      catch (const std::exception &e)
        {
          // Name the subsection and the file line of a pattern error.
          AssertThrow(false,
                      ExcMessage(cellfront::describe_parameter_error(
                        text,
                        origins,
                        cellfront::error_message(e))));
        }
      problem.set_parameter_text(text);
      problem.setup();
      return problem.run() ? 0 : 2;
    }
  catch (const std::exception &e)
    {
      if (root)
        std::cerr << "cellfront: error: " << cellfront::error_message(e)
                  << std::endl;
      return 1;
    }
}
