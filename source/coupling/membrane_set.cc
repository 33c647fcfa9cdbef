#include <cellfront/core/simulation_control.h>
#include <cellfront/core/units.h>
#include <cellfront/coupling/membrane_set.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace cellfront
{
  namespace coupling
  {
    using namespace dealii;

    template <int dim>
    MembraneSet<dim>::MembraneSet(const MembraneSetup<dim> &setup)
      : setup(setup)
    {}



    template <int dim>
    MembraneSet<dim>::~MembraneSet() = default;



    template <int dim>
    void
    MembraneSet<dim>::start_membranes()
    {
      const Units &units = *setup.units;
      if (setup.adhesion->enabled())
        bonds = std::make_unique<adhesion::CellAdhesion<dim>>(
          cells(),
          *setup.adhesion,
          setup.channel_height * units.length_scale * 1e-6,
          units);
      update_forces();
      initial_energy = membrane_energy();
    }



    template <int dim>
    void
    MembraneSet<dim>::bound_by_bonds(const double         scale,
                                     const TimeStepBound &bound) const
    {
      const SimulationControl &control = *setup.control;
      const double             c_b
        = setup.coupling->semi_implicit_bonds ?
            control.semi_implicit_bond_step_factor * control.bond_stability :
            control.bond_stability;
      if (!bonds || c_b == 0.)
        return;
      const double k = bonds->stiffest_bond(cells());
      if (k > 0)
        bound(c_b * scale / k, "bonds");
    }



    template <int dim>
    void
    MembraneSet<dim>::begin_step(const VectorType &velocity,
                                 Indicator<dim>   *indicator)
    {
      begin_markers(velocity);
      if (indicator)
        indicator->update(cells());
    }



    template <int dim>
    void
    MembraneSet<dim>::finish_step(const VectorType &new_velocity,
                                  const double      dt)
    {
      move_markers(new_velocity, dt);
      if (bonds)
        bonds->advance(cells(), dt);
    }



    template <int dim>
    typename MembraneSet<dim>::State
    MembraneSet<dim>::save() const
    {
      State state{save_membranes(), {}};
      if (bonds)
        state.bonds = bonds->save();
      return state;
    }



    template <int dim>
    void
    MembraneSet<dim>::restore(const State &state)
    {
      restore_membranes(state.membranes);
      if (bonds)
        bonds->restore(state.bonds);
    }



    template <int dim>
    void
    MembraneSet<dim>::resume(const unsigned int next_output)
    {
      update_forces();
      resume_files(next_output);
    }



    template <int dim>
    std::vector<adhesion::MicrovilliSummary>
    MembraneSet<dim>::bond_summaries() const
    {
      return bonds ? bonds->summaries(cells()) :
                     std::vector<adhesion::MicrovilliSummary>();
    }



    template <int dim>
    void
    MembraneSet<dim>::start(const double time, ConditionalOStream &out)
    {
      initial_bonds = bond_summaries();
      write_row(time, initial_bonds);
      for (unsigned int i = 0; i < initial_bonds.size(); ++i)
        out << "cell " << i << ": " << initial_bonds[i].bonded
            << " bonded microvilli at the start, "
            << std::lround(initial_bonds[i].bonds) << " bonds" << std::endl;
    }



    template <int dim>
    void
    MembraneSet<dim>::write_time_series(
      const double                                    time,
      const std::vector<adhesion::MicrovilliSummary> &bonds)
    {
      deformation_history.push_back(write_row(time, bonds));
    }



    template <int dim>
    void
    MembraneSet<dim>::report(const double        time,
                             ConditionalOStream &out,
                             ConditionalOStream &verbose) const
    {
      char line[256];
      report_shapes(time, out, verbose);
      // Energy balance of the membranes: what they store plus what their
      // forces did on the fluid is conserved (to the trapezoidal rule over
      // the marker paths, O(dX^3) per step).
      const double stored   = membrane_energy() - initial_energy;
      const double work     = membrane_work();
      const double scale    = std::max(std::abs(stored), std::abs(work));
      const double mismatch = scale > 0 ? std::abs(stored + work) / scale : 0.;
      verbose << "membrane energy change " << stored
              << ", work of the membrane forces on the fluid " << work
              << ", relative mismatch " << mismatch << std::endl;
      std::snprintf(line,
                    sizeof(line),
                    "membrane energy change %.3e [solver units]; energy + "
                    "work on the fluid conserved to 1e-3: %s\n",
                    stored,
                    mismatch <= 1e-3 ? "yes" : "NO");
      out << line;
      if (!deformation_history.empty())
        {
          out << "cell 0 D at 1/4, 1/2, 3/4 and all of the run:";
          const unsigned int n = deformation_history.size();
          for (const double f : {0.25, 0.5, 0.75, 1.})
            {
              const unsigned int k = std::min<unsigned int>(
                n - 1,
                static_cast<unsigned int>(std::lround(f * n)) - 1);
              std::snprintf(line,
                            sizeof(line),
                            " %.3f",
                            deformation_history[k]);
              out << line;
            }
          out << std::endl;
        }
      if (!bonds)
        return;
      const auto a = bond_summaries();
      for (unsigned int i = 0; i < a.size(); ++i)
        {
          std::snprintf(line,
                        sizeof(line),
                        "cell %u: %u bonded microvilli at the end; %u "
                        "clusters formed after the start, %u broken, %u of "
                        "them rearmost; first rupture at the trailing edge: "
                        "%s\n",
                        i,
                        a[i].bonded,
                        a[i].formed,
                        a[i].ruptures,
                        a[i].trailing_ruptures,
                        a[i].ruptures == 0          ? "none" :
                        a[i].first_rupture_trailing ? "yes" :
                                                      "no");
          out << line;
        }
      report_contact(out);
    }

    template class MembraneSet<2>;
    template class MembraneSet<3>;
  } // namespace coupling
} // namespace cellfront
