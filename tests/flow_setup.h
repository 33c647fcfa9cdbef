// The parameter objects a .cc test of the flow solver needs, initialized
// from a parameter text (deal.II's ParameterAcceptor: the objects declare
// their entries, then the text is parsed).
#pragma once

#include <cellfront/core/channel_mesh.h>
#include <cellfront/core/units.h>
#include <cellfront/flow/boundary_conditions.h>
#include <cellfront/flow/flow_parameters.h>
#include <cellfront/flow/material_model.h>

#include <deal.II/base/parameter_acceptor.h>

#include <sstream>

namespace cellfront_tests
{
  struct FlowSetup
  {
    cellfront::Units                       units;
    cellfront::ChannelMesh<2>              mesh;
    cellfront::flow::MaterialModel<2>      material;
    cellfront::flow::BoundaryConditions<2> boundary_conditions;
    cellfront::flow::FlowParameters        flow_parameters;

    explicit FlowSetup(const char *parameters)
    {
      std::istringstream text(parameters);
      dealii::ParameterAcceptor::initialize(text);
      units.set_reference_viscosity(material.reference_viscosity());
      material.initialize(units);
      boundary_conditions.initialize(units, mesh.height(units));
    }
  };
} // namespace cellfront_tests
