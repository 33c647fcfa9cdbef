// cellfront: front-tracking simulation of cell adhesion and detachment in
// microfluidic channels. Usage: cellfront scene.prm | --print-parameters.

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

  if (argc != 2 || std::string(argv[1]) == "--help"
      || std::string(argv[1]) == "-h")
    {
      if (root)
        print_usage();
      return argc == 2 ? 0 : 1;
    }

  try
    {
      cellfront::scene::Scene<2> problem(MPI_COMM_WORLD);
      if (std::string(argv[1]) == "--print-parameters")
        {
          ParameterAcceptor::declare_all_parameters();
          if (root)
            ParameterAcceptor::prm.print_parameters(std::cout,
                                                    ParameterHandler::PRM);
          return 0;
        }
      // Includes are resolved from the including file's folder.
      std::vector<std::string> origins;
      const std::string        text
        = cellfront::read_parameter_file(argv[1], &origins);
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
