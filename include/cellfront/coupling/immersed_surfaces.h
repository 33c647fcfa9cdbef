#pragma once

#include <cellfront/coupling/coupling_parameters.h>
#include <cellfront/coupling/delta_coupling.h>
#include <cellfront/coupling/force_cache.h>
#include <cellfront/coupling/heun_step.h>
#include <cellfront/front/surface_cell.h>

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <deal.II/lac/affine_constraints.h>
#include <deal.II/lac/trilinos_vector.h>

#include <memory>
#include <stdexcept>
#include <vector>

namespace cellfront
{
  namespace adhesion
  {
    template <int dim>
    class CellAdhesion;
  }

  namespace coupling
  {
    /**
     * The membranes of a 3D scene's cells (closed triangulated surfaces,
     * nuclei's too),
     * immersed in the flow: the 3D counterpart of ImmersedFronts<2>, with
     * the same stages of one time step. Elastic vertex forces (the exact
     * gradient of the discrete energy, front::add_surface_elastic_forces)
     * are spread with DeltaCoupling<3> (the tensor-product kernel); the
     * vertices move with the interpolated velocity (Heun); each step checks
     * that no triangle folded and that no cell's volume drifted more than
     * 'front coupling/maximum area change', then restores the volume if
     * 'conserve area' is on (front::TriangulatedSurface::restore_volume):
     * every membrane, a cell's and its nucleus's, keeps its own volume.
     * The membrane force is explicit, or semi-implicit as in 2D
     * (forces_for_step(); front::SurfaceStiffness).
     *
     * Parallel work is owner-computes: every rank stores every vertex (24
     * bytes each); the coupling (weights, interpolation, spreading) is done
     * by each rank on its own fluid cells, and the per-element membrane work
     * (elastic and bending forces, the time-step bounds) by each rank on its
     * share of every membrane's triangles and hinges (front::WorkShare),
     * summed or reduced over the ranks once per step. What every rank still
     * repeats is linear in the vertices and cheap beside it: the Heun
     * update, the fold and volume checks, the volume correction, the bonds
     * (doc/detachment_3d.md, "Cost").
     */
    class ImmersedSurfaces
    {
    public:
      using VectorType = dealii::TrilinosWrappers::MPI::Vector;

      /// As ImmersedFronts: couple to the velocity space of degree
      /// `degree`, the kernel width from the finest cells' edge;
      /// `viscosities`: the viscosity that sets the mobility of a cell
      /// membrane's and of a nucleus's vertices (solver units), for the
      /// semi-implicit membrane force.
      ImmersedSurfaces(std::vector<front::SurfaceCell> cells,
                       const CouplingParameters       &parameters,
                       const dealii::DoFHandler<3>    &velocity_dofs,
                       const unsigned int              degree,
                       const double                    finest_cell,
                       const std::pair<double, double> viscosities = {1., 1.});

      /// Stage "fronts": the coupling weights at X^n and u^n(X^n).
      void
      begin_step(const VectorType &velocity);

      /// Stage "forces": the elastic forces at the current vertices, and the
      /// bond forces of `adhesion` (if not null), once per state of the
      /// vertices and bonds; accumulates the elastic forces' work on the
      /// fluid.
      void
      update_forces(const adhesion::CellAdhesion<3> *adhesion = nullptr);

      /// Stage "forces", for a flow step of size `dt`, after
      /// update_forces() and begin_step(): the forces to spread. Explicit:
      /// those of update_forces(). Semi-implicit: as
      /// ImmersedFronts::forces_for_step(), F* = F - K dX with
      ///   (I / (dt m) + K) dX = U^n / m + F + F_bonds - F_last,
      /// K the membranes' elastic stiffness (front::SurfaceStiffness;
      /// bending stays explicit), with the bonds of `adhesion` as springs
      /// if 'semi-implicit bonds', and m = 1 / (c_m mu h) a vertex's
      /// mobility through the kernel ('semi-implicit mobility constant'
      /// c_m; doc/numerics.md, "Semi-implicit membrane force").
      void
      forces_for_step(const double                     dt,
                      const adhesion::CellAdhesion<3> *adhesion = nullptr);

      /// Spread the forces onto a momentum right-hand side (not
      /// compressed).
      void
      spread_forces(const dealii::AffineConstraints<double> &constraints,
                    VectorType                              &rhs) const;

      /// Stage "markers": Heun with u^n(X^n) and u^{n+1}(X*), the checks
      /// (throw with a clear message), then the volume correction.
      void
      move_markers(const VectorType &new_velocity, const double dt);

      const std::vector<front::SurfaceCell> &
      cells() const
      {
        return cell_list;
      }
      std::vector<dealii::Point<3>>
      markers() const
      {
        return front::all_vertices(cell_list);
      }
      /// For the explicit time-step bounds, per membrane in the order of
      /// front::for_each_surface(): the stiffest triangle's d tau / d lambda
      /// (front::stiffest_triangle) and the shortest edge, each rank
      /// computing its share, reduced over the ranks (call on every rank).
      struct MembraneBounds
      {
        std::vector<double> stiffest;
        std::vector<double> shortest_edge;
      };
      MembraneBounds
      membrane_bounds() const;

      /// The vertex forces of update_forces(): elastic plus bonds.
      const std::vector<dealii::Tensor<1, 3>> &
      forces() const
      {
        return vertex_forces;
      }
      /// Of them, the bonds' (zero without adhesion).
      const std::vector<dealii::Tensor<1, 3>> &
      adhesion_forces() const
      {
        return bond_forces;
      }

      /// What a retried step goes back to.
      struct State
      {
        std::vector<front::SurfaceCell>   cells;
        std::vector<dealii::Tensor<1, 3>> last_spread_forces;
      };
      State
      save() const
      {
        return {cell_list, last_spread_forces};
      }
      void
      restore(const State &saved);

      /// Stored elastic energy, and the work of the forces on the fluid
      /// since the start (trapezoidal rule along the vertex paths), as
      /// ImmersedFronts: E(t) - E(0) = -work(t) to O(dX^3) per step.
      double
      membrane_energy() const
      {
        return front::surface_energy(cell_list);
      }
      double
      membrane_work() const
      {
        return force_cache.work();
      }

      /// The largest relative volume change of a cell in one step, before
      /// the correction undid it (with 'conserve area'; otherwise the
      /// change is kept and shows in the diagnostics' volume change).
      double
      largest_volume_drift() const
      {
        return largest_drift;
      }

      double
      support_radius() const
      {
        return coupling->support_radius();
      }
      /// Kernel width parameter h_e (solver units).
      double
      kernel_width() const
      {
        return coupling->kernel_width();
      }
      /// The kernel that spreads and interpolates (shared with the Poisson
      /// indicator, so both use the same object).
      std::shared_ptr<const DeltaKernel>
      kernel() const
      {
        return delta_kernel;
      }

      /// Read or write the vertices of every membrane and the work done so
      /// far, for a checkpoint (cellfront/core/archive.h); the references
      /// and laws come from the scene. As ImmersedFronts: after reading, the
      /// forces are recomputed at the next update_forces(), which adds no
      /// work for the jump to the read vertices.
      template <class Archive>
      void
      serialize(Archive &ar)
      {
        front::for_each_surface(cell_list, [&ar](front::ElasticSurface &s) {
          std::vector<dealii::Point<3>> x = s.membrane.positions();
          ar(x);
          if (Archive::is_loading)
            {
              if (x.size() != s.membrane.n_vertices())
                throw std::runtime_error(
                  "the checkpoint's membranes and the scene's differ in "
                  "their vertices.");
              s.membrane.set_positions(x);
            }
        });
        ar(force_cache, largest_drift, last_spread_forces);
      }

    private:
      void
      set_all_markers(const std::vector<dealii::Point<3>> &x);

      std::vector<front::SurfaceCell> cell_list;
      const CouplingParameters       &parameters;
      MPI_Comm                        communicator;
      /// This rank's share of every membrane's triangles and hinges.
      front::WorkShare                   share;
      std::shared_ptr<const DeltaKernel> delta_kernel;
      std::unique_ptr<DeltaCoupling<3>>  coupling;

      double                    finest_cell;
      std::pair<double, double> viscosities;

      HeunStep<3>                       heun;
      std::vector<dealii::Tensor<1, 3>> vertex_forces;
      std::vector<dealii::Tensor<1, 3>> bond_forces;
      /// Semi-implicit only: the forces of forces_for_step(), those spread
      /// in the last accepted step (F_last), and the markers' state they
      /// belong to.
      std::vector<dealii::Tensor<1, 3>> step_forces, last_spread_forces;
      long                              step_forces_markers = -1;
      /// The state the forces belong to, and the work done so far.
      ForceCache<3> force_cache;
      double        largest_drift = 0.;
    };
  } // namespace coupling
} // namespace cellfront
