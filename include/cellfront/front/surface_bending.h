#pragma once

#include <cellfront/front/triangulated_surface.h>
#include <cellfront/front/work_share.h>

#include <deal.II/base/tensor.h>

#include <array>
#include <vector>

namespace cellfront
{
  namespace front
  {
    /**
     * Bending rigidity of a triangulated membrane: the dihedral-angle energy
     * of Kantor & Nelson (1987),
     *
     *   E = k_e sum_edges [1 - cos(theta_e - theta0_e)],
     *
     * theta_e the signed angle between the normals of the two triangles of
     * edge e and theta0_e its value in the reference state (so the reference
     * shape is unstressed, as the 2D ring's reference curvature). For a mesh
     * of near-equilateral triangles this is Helfrich's kappa/2 int (c1 + c2 -
     * c1_ref - c2_ref)^2 dA, plus a Gaussian-curvature term, when k_e = 4
     * kappa / sqrt(3) (doc/detachment_3d.md, "Bending in 3D", derives it;
     * the test surface_bending checks it on icospheres, 3.6 % stiffer).
     *
     * The forces are the exact gradient of E: with e = b - a shared by the
     * triangles (a, b, c) and (b, a, d), h_c and h_d the heights of c and d
     * over the edge, grad_c theta = -n1 / h_c, grad_d theta = -n2 / h_d, and
     * the edge vertices carry the rest by the projections of c and d on the
     * edge (Bridson, Marino & Fedkiw 2003), so that force and torque sum to
     * zero.
     */
    class SurfaceBending
    {
    public:
      /// The hinges of `reference` and their angles; `kappa` in the
      /// surface's units (energy).
      SurfaceBending(const TriangulatedSurface &reference, const double kappa);

      double
      rigidity() const
      {
        return kappa;
      }

      /// Add the bending forces on the fluid (minus dE/dx) to `forces`, one
      /// per vertex (resized if empty): of the hinges of `share` (default:
      /// all).
      void
      add_forces(const TriangulatedSurface         &surface,
                 std::vector<dealii::Tensor<1, 3>> &forces,
                 const WorkShare                   &share = {}) const;

      double
      energy(const TriangulatedSurface &surface) const;

      /// The signed dihedral angle of every hinge (the order of the
      /// constructor's edge list), for tests and diagnostics.
      std::vector<double>
      angles(const TriangulatedSurface &surface) const;

    private:
      /// Edge (a, b) with the opposite vertices c of triangle (a, b, c) and
      /// d of triangle (b, a, d).
      struct Hinge
      {
        std::array<unsigned int, 4> v;
        double                      reference_angle;
      };

      std::vector<Hinge> hinges;
      double             kappa;
      double             edge_constant;
    };
  } // namespace front
} // namespace cellfront
