#pragma once

#include <deal.II/base/point.h>
#include <deal.II/base/tensor.h>

#include <vector>

namespace cellfront
{
  namespace front
  {
    /// Deformation of the equivalent ellipse of a closed front (the ellipse
    /// with the same area moments): D = (a - b) / (a + b) and the inclination
    /// theta of its major axis to the x axis, in (-pi/2, pi/2].
    struct EllipseMeasures
    {
      double D;
      double theta;
      double major;
      double minor;
    };

    /**
     * A closed polygon of Lagrangian markers, ordered counter-clockwise,
     * segment k joining marker k to marker k+1 (mod n). The reference
     * (stress-free) state is the configuration given at construction: markers
     * are material points, never redistributed. Two-dimensional.
     */
    template <int dim>
    class Front
    {
    public:
      /// Markers in any orientation; they are reordered counter-clockwise.
      explicit Front(const std::vector<dealii::Point<dim>> &markers);

      unsigned int
      n_markers() const
      {
        return x.size();
      }
      const std::vector<dealii::Point<dim>> &
      positions() const
      {
        return x;
      }
      void
      set_positions(const std::vector<dealii::Point<dim>> &new_positions);

      /// Reference length of segment k.
      double
      reference_length(const unsigned int k) const
      {
        return l_ref[k];
      }
      double
      reference_area() const
      {
        return area_ref;
      }

      /// Vector from marker k to marker k+1.
      dealii::Tensor<1, dim>
      segment(const unsigned int k) const;

      /// Turning angle at marker k, from segment k-1 to segment k, in
      /// (-pi, pi]; positive where the front bends counter-clockwise.
      double
      turning_angle(const unsigned int k) const;
      /// The same in the reference configuration.
      double
      reference_turning_angle(const unsigned int k) const
      {
        return theta_ref[k];
      }

      /// Move every marker along its vertex normal by one common distance
      /// so that the enclosed area equals the reference area again (a
      /// volume-conserving correction: the fluids inside are incompressible,
      /// and the interpolated velocity is only approximately
      /// divergence-free). Returns the distance (positive: outward).
      double
      restore_reference_area();

      double
      area() const;
      dealii::Point<dim>
      centroid() const;
      EllipseMeasures
      ellipse() const;
      /// Smallest and largest x and y of the markers.
      std::pair<dealii::Point<dim>, dealii::Point<dim>>
      bounding_box() const;
      /// True if two non-adjacent segments cross (a tangled front).
      bool
      self_intersecting() const;
      /// Signed distance to the polygon: negative inside.
      double
      signed_distance(const dealii::Point<dim> &p) const;

      /// Read or write the markers and the reference state (checkpoints:
      /// cellfront/core/archive.h).
      template <class Archive>
      void
      serialize(Archive &ar)
      {
        ar(x, l_ref, theta_ref, area_ref);
      }

    private:
      std::vector<dealii::Point<dim>> x;
      std::vector<double>             l_ref;
      std::vector<double>             theta_ref;
      double                          area_ref;
    };
  } // namespace front
} // namespace cellfront
