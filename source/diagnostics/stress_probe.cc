#include <cellfront/coupling/delta_coupling.h>
#include <cellfront/diagnostics/stress_probe.h>

#include <algorithm>

namespace cellfront
{
  namespace diagnostics
  {
    using namespace dealii;

    template <int dim>
    std::vector<double>
    fluid_tangential_stress(const DoFHandler<dim>               &velocity_dofs,
                            const TrilinosWrappers::MPI::Vector &velocity,
                            const std::vector<front::Cell<dim>> &cells,
                            const double                         offset,
                            const double plasma_viscosity)
    {
      // Probe points on the outward vertex normals (fronts are
      // counter-clockwise).
      std::vector<Point<dim>>     probes;
      std::vector<Tensor<1, dim>> normals, tangents;
      const auto                  add_front = [&](const front::Front<dim> &f) {
        const unsigned int n = f.n_markers();
        for (unsigned int k = 0; k < n; ++k)
          {
            Tensor<1, dim> t = f.segment(k) / f.segment(k).norm()
                               + f.segment((k + n - 1) % n)
                                   / f.segment((k + n - 1) % n).norm();
            t /= t.norm();
            const Tensor<1, dim> normal({t[1], -t[0]});
            Point<dim>           x = f.positions()[k] + offset * normal;
            x[1] = std::max(x[1], 1e-3 * offset);
            probes.push_back(x);
            normals.push_back(normal);
            tangents.push_back(t);
          }
      };
      for (const auto &c : cells)
        {
          add_front(c.membrane);
          if (c.nucleus)
            add_front(*c.nucleus);
        }
      coupling::DeltaCoupling<dim> probe(
        velocity_dofs,
        coupling::DeltaCoupling<dim>::Method::point_evaluation,
        offset,
        1);
      probe.reinit(probes);
      std::vector<Tensor<2, dim>> gradients;
      probe.interpolate_gradient(velocity, gradients);
      std::vector<double> stress(probes.size());
      for (unsigned int k = 0; k < probes.size(); ++k)
        stress[k] = plasma_viscosity * tangents[k]
                    * ((gradients[k] + transpose(gradients[k])) * normals[k]);
      return stress;
    }

    template std::vector<double>
    fluid_tangential_stress(const DoFHandler<2> &,
                            const TrilinosWrappers::MPI::Vector &,
                            const std::vector<front::Cell<2>> &,
                            const double,
                            const double);
  } // namespace diagnostics
} // namespace cellfront
