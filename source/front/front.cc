#include <cellfront/front/front.h>

#include <deal.II/base/exceptions.h>

#include <algorithm>
#include <cmath>
#include <limits>

namespace cellfront
{
  namespace front
  {
    using namespace dealii;

    template <int dim>
    Front<dim>::Front(const std::vector<Point<dim>> &markers)
      : x(markers)
    {
      static_assert(dim == 2, "Fronts are closed polygons in 2D.");
      AssertThrow(x.size() >= 3,
                  ExcMessage("A front needs at least 3 markers, not "
                             + std::to_string(x.size()) + "."));
      if (area() < 0)
        std::reverse(x.begin(), x.end());
      l_ref.resize(x.size());
      for (unsigned int k = 0; k < x.size(); ++k)
        {
          l_ref[k] = segment(k).norm();
          AssertThrow(l_ref[k] > 0,
                      ExcMessage("Two consecutive front markers coincide."));
        }
      area_ref = area();
      theta_ref.resize(x.size());
      for (unsigned int k = 0; k < x.size(); ++k)
        theta_ref[k] = turning_angle(k);
    }



    template <int dim>
    void
    Front<dim>::set_positions(const std::vector<Point<dim>> &new_positions)
    {
      AssertDimension(new_positions.size(), x.size());
      x = new_positions;
    }



    template <int dim>
    Tensor<1, dim>
    Front<dim>::segment(const unsigned int k) const
    {
      return x[(k + 1) % x.size()] - x[k];
    }



    template <int dim>
    double
    Front<dim>::turning_angle(const unsigned int k) const
    {
      const Tensor<1, dim> a = segment((k + x.size() - 1) % x.size());
      const Tensor<1, dim> b = segment(k);
      return std::atan2(a[0] * b[1] - a[1] * b[0], a * b);
    }



    template <int dim>
    double
    Front<dim>::restore_reference_area()
    {
      // With x_k -> x_k + delta n_k (n_k: unit vertex normal, along
      // perp(x_{k+1} - x_{k-1}), outward for a counter-clockwise polygon)
      // the shoelace area is exactly quadratic in delta:
      // A + a1 delta + a2 delta^2. Take the root nearest zero.
      const unsigned int          n = x.size();
      std::vector<Tensor<1, dim>> normal(n);
      for (unsigned int k = 0; k < n; ++k)
        {
          const Tensor<1, dim> chord = x[(k + 1) % n] - x[(k + n - 1) % n];
          normal[k] = Tensor<1, dim>({chord[1], -chord[0]}) / chord.norm();
        }
      const auto cross = [](const Tensor<1, dim> &a, const Tensor<1, dim> &b) {
        return a[0] * b[1] - a[1] * b[0];
      };
      double a1 = 0, a2 = 0;
      for (unsigned int k = 0; k < n; ++k)
        {
          const unsigned int next = (k + 1) % n;
          a1 += 0.5 * (cross(normal[k], x[next]) + cross(x[k], normal[next]));
          a2 += 0.5 * cross(normal[k], normal[next]);
        }
      const double c     = area_ref - area();
      const double delta = 2. * c / (a1 + std::sqrt(a1 * a1 + 4. * a2 * c));
      for (unsigned int k = 0; k < n; ++k)
        x[k] += delta * normal[k];
      return delta;
    }



    template <int dim>
    double
    Front<dim>::area() const
    {
      double a = 0;
      for (unsigned int k = 0; k < x.size(); ++k)
        {
          const Point<dim> &p = x[k], &q = x[(k + 1) % x.size()];
          a += p[0] * q[1] - q[0] * p[1];
        }
      return 0.5 * a;
    }



    template <int dim>
    Point<dim>
    Front<dim>::centroid() const
    {
      double     a = 0;
      Point<dim> c;
      for (unsigned int k = 0; k < x.size(); ++k)
        {
          const Point<dim> &p = x[k], &q = x[(k + 1) % x.size()];
          const double      w = p[0] * q[1] - q[0] * p[1];
          a += w;
          c[0] += (p[0] + q[0]) * w;
          c[1] += (p[1] + q[1]) * w;
        }
      return Point<dim>(c[0] / (3. * a), c[1] / (3. * a));
    }



    template <int dim>
    EllipseMeasures
    Front<dim>::ellipse() const
    {
      // Second area moments about the centroid (Green's theorem per segment).
      const Point<dim> c = centroid();
      double           a = 0, ixx = 0, iyy = 0, ixy = 0;
      for (unsigned int k = 0; k < x.size(); ++k)
        {
          const Tensor<1, dim> p = x[k] - c, q = x[(k + 1) % x.size()] - c;
          const double         w = p[0] * q[1] - q[0] * p[1];
          a += 0.5 * w;
          ixx += w * (p[1] * p[1] + p[1] * q[1] + q[1] * q[1]) / 12.;
          iyy += w * (p[0] * p[0] + p[0] * q[0] + q[0] * q[0]) / 12.;
          ixy += w
                 * (p[0] * q[1] + 2. * p[0] * p[1] + 2. * q[0] * q[1]
                    + q[0] * p[1])
                 / 24.;
        }
      // ixx = int y^2, iyy = int x^2, ixy = int x y. Principal moments of the
      // tensor [[int x^2, int xy], [int xy, int y^2]].
      const double mean = 0.5 * (iyy + ixx);
      const double diff = 0.5 * (iyy - ixx);
      const double r    = std::sqrt(diff * diff + ixy * ixy);
      const double l1 = mean + r, l2 = std::max(mean - r, 0.);
      // An ellipse with semi-axes A, B has moments pi A^3 B / 4, pi A B^3 / 4.
      const double A = std::pow(16. * l1 * l1 * l1 / (M_PI * M_PI * l2), 0.125);
      const double B = std::pow(16. * l2 * l2 * l2 / (M_PI * M_PI * l1), 0.125);
      EllipseMeasures e;
      e.major = A;
      e.minor = B;
      e.D     = (A - B) / (A + B);
      e.theta = 0.5 * std::atan2(2. * ixy, iyy - ixx);
      (void)a;
      return e;
    }



    template <int dim>
    std::pair<Point<dim>, Point<dim>>
    Front<dim>::bounding_box() const
    {
      Point<dim> lo = x[0], hi = x[0];
      for (const auto &p : x)
        for (unsigned int d = 0; d < dim; ++d)
          {
            lo[d] = std::min(lo[d], p[d]);
            hi[d] = std::max(hi[d], p[d]);
          }
      return {lo, hi};
    }



    namespace
    {
      double
      cross(const Tensor<1, 2> &a, const Tensor<1, 2> &b)
      {
        return a[0] * b[1] - a[1] * b[0];
      }
    } // namespace



    template <int dim>
    bool
    Front<dim>::self_intersecting() const
    {
      const unsigned int n = x.size();
      for (unsigned int i = 0; i < n; ++i)
        {
          const Point<dim> &a = x[i], &b = x[(i + 1) % n];
          for (unsigned int j = i + 2; j < n; ++j)
            {
              if (i == 0 && j == n - 1)
                continue; // adjacent through the closing segment
              const Point<dim> &c = x[j], &d = x[(j + 1) % n];
              const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
              const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
              if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0))
                  && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0)))
                return true;
            }
        }
      return false;
    }



    template <int dim>
    double
    Front<dim>::signed_distance(const Point<dim> &p) const
    {
      const unsigned int n        = x.size();
      double             min_dist = std::numeric_limits<double>::max();
      bool               inside   = false;
      for (unsigned int k = 0; k < n; ++k)
        {
          const Point<dim>    &a = x[k], &b = x[(k + 1) % n];
          const Tensor<1, dim> s = b - a;
          const double         t = std::clamp(((p - a) * s) / (s * s), 0., 1.);
          min_dist               = std::min(min_dist, (p - (a + t * s)).norm());
          // Crossing number along +x.
          if ((a[1] > p[1]) != (b[1] > p[1]))
            {
              const double xc = a[0] + (p[1] - a[1]) / (b[1] - a[1]) * s[0];
              if (p[0] < xc)
                inside = !inside;
            }
        }
      return inside ? -min_dist : min_dist;
    }

    template class Front<2>;
  } // namespace front
} // namespace cellfront
