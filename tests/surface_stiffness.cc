// The stiffness of the 3D semi-implicit membrane force
// (front::SurfaceStiffness) against central differences of the explicit vertex
// forces (front::add_surface_elastic_forces): on a sphere stretched unequally
// in three directions (every triangle in tension) nothing is clipped and K v
// must be -dF/dX . v, for the neo-Hookean and the Skalak law; K v must sum to
// zero (K annihilates translations); on a shrunk sphere (compressed triangles)
// the negative eigenvalues are clipped and K stays semidefinite; and the
// shifted solve must satisfy its own system (I / (dt m) + K) dX = b and tend to
// the explicit force's change dt m K b at small dt m.
#include <cellfront/front/semi_implicit_membrane.h>
#include <cellfront/front/surface_law.h>
#include <cellfront/front/surface_stiffness.h>
#include <cellfront/front/triangulated_surface.h>

#include <cmath>
#include <memory>

#include "tests.h"

using namespace dealii;
using namespace cellfront;
using cellfront_tests::check;
using cellfront_tests::sci;

namespace
{
  using Vectors = std::vector<Tensor<1, 3>>;

  double
  norm(const Vectors &v)
  {
    double s = 0;
    for (const auto &x : v)
      s += x.norm_square();
    return std::sqrt(s);
  }

  double
  dot(const Vectors &a, const Vectors &b)
  {
    double s = 0;
    for (unsigned int i = 0; i < a.size(); ++i)
      s += a[i] * b[i];
    return s;
  }

  /// A smooth field over the vertices, different in each component.
  Vectors
  smooth_field(const front::TriangulatedSurface &s, const double phase)
  {
    Vectors v(s.n_vertices());
    for (unsigned int i = 0; i < v.size(); ++i)
      {
        const Point<3> &x = s.positions()[i];
        v[i]              = Tensor<1, 3>({std::sin(2. * x[1] + phase),
                                          std::cos(3. * x[2] - phase) * x[0],
                                          x[0] * x[1] + 0.5 * std::sin(x[2] + phase)});
      }
    return v;
  }

  front::TriangulatedSurface
  scaled(const front::TriangulatedSurface &s, const Tensor<1, 3> &factors)
  {
    front::TriangulatedSurface result = s;
    std::vector<Point<3>>      x      = s.positions();
    for (auto &p : x)
      for (unsigned int d = 0; d < 3; ++d)
        p[d] *= factors[d];
    result.set_positions(x);
    return result;
  }

  Vectors
  forces(const front::TriangulatedSurface &s,
         const front::SurfaceReference    &reference,
         const front::SurfaceLaw          &law)
  {
    Vectors F;
    front::add_surface_elastic_forces(s, reference, law, F);
    return F;
  }

  /// |K v + (F(X + e v) - F(X - e v)) / 2e| / |K v|.
  double
  difference_from_forces(const front::TriangulatedSurface &s,
                         const front::SurfaceReference    &reference,
                         const front::SurfaceLaw          &law,
                         const front::SurfaceStiffness    &K,
                         const Vectors                    &v)
  {
    Vectors k_v;
    K.vmult(v, k_v);
    const double          eps  = 1e-5 / norm(v);
    std::vector<Point<3>> plus = s.positions(), minus = s.positions();
    for (unsigned int i = 0; i < v.size(); ++i)
      {
        plus[i] += eps * v[i];
        minus[i] -= eps * v[i];
      }
    front::TriangulatedSurface sp = s, sm = s;
    sp.set_positions(plus);
    sm.set_positions(minus);
    const Vectors Fp = forces(sp, reference, law);
    const Vectors Fm = forces(sm, reference, law);
    Vectors       difference(v.size());
    for (unsigned int i = 0; i < v.size(); ++i)
      difference[i] = k_v[i] + (Fp[i] - Fm[i]) / (2. * eps);
    return norm(difference) / norm(k_v);
  }
} // namespace

int
main()
{
  bool ok = true;

  const front::TriangulatedSurface reference_surface
    = front::icosphere(Point<3>(0.2, -0.1, 0.3), 1., 3);
  const front::SurfaceReference reference(reference_surface);
  // Stretched by 15%, 10% and 5%: every triangle in tension. The Skalak
  // law (C = 10) softens a triangle's shear at that area stretch, so its
  // triangles are clipped there; at 3%, 2% and 1% they are not.
  const front::TriangulatedSurface stretched
    = scaled(reference_surface, Tensor<1, 3>({1.15, 1.10, 1.05}));
  const front::TriangulatedSurface stretched_less
    = scaled(reference_surface, Tensor<1, 3>({1.03, 1.02, 1.01}));

  const core::PluginParameterValues skalak
    = cellfront_tests::skalak_parameters(10.);
  for (const std::string name : {"neo-Hookean", "Skalak"})
    {
      const auto law
        = front::create_surface_law(name,
                                    2.5,
                                    std::string(name) == "Skalak" ?
                                      skalak :
                                      core::PluginParameterValues());
      const front::TriangulatedSurface &surface
        = std::string(name) == "Skalak" ? stretched_less : stretched;
      const front::SurfaceStiffness K(surface, reference, *law);
      ok &= check(name + ", stretched: no triangle clipped ("
                    + std::to_string(K.n_clipped()) + ")",
                  K.n_clipped() == 0);
      const Vectors v = smooth_field(surface, 0.3);
      // Central differences: O(eps^2) ~ 1e-10 relative; C from differences
      // of S at 1e-5 of the metric's scale: the same order.
      const double difference
        = difference_from_forces(surface, reference, *law, K, v);
      // (Differences and sums at round-off or truncation size are not
      // printed: their digits differ between machines.)
      ok &= check(name + ", stretched: K v = -dF/dX v to 1e-7",
                  difference <= 1e-7);
      Vectors k_v;
      K.vmult(v, k_v);
      Tensor<1, 3> total;
      for (const auto &f : k_v)
        total += f;
      ok &= check(name + ", K v sums to zero to 1e-12",
                  total.norm() <= 1e-12 * norm(k_v));
    }

  // Shrunk by 10-30%: compressed triangles, clipped; K semidefinite.
  {
    const auto law = front::create_surface_law("neo-Hookean", 2.5, {});
    const front::TriangulatedSurface shrunk
      = scaled(reference_surface, Tensor<1, 3>({0.7, 0.9, 0.8}));
    const front::SurfaceStiffness K(shrunk, reference, *law);
    ok &= check("shrunk: triangles clipped (" + std::to_string(K.n_clipped())
                  + " of " + std::to_string(shrunk.n_triangles()) + ")",
                K.n_clipped() > 0);
    double smallest = 1.;
    for (const double phase : {0., 0.7, 1.9, 3.1})
      {
        const Vectors v = smooth_field(shrunk, phase);
        Vectors       k_v;
        K.vmult(v, k_v);
        smallest = std::min(smallest, dot(v, k_v) / (norm(v) * norm(k_v)));
      }
    ok &= check("shrunk: v . K v >= 0 (smallest cosine " + sci(smallest) + ")",
                smallest >= 0.);
  }

  // The shifted solve: its own system, and the explicit limit.
  {
    const auto law = front::create_surface_law("neo-Hookean", 2.5, {});
    const front::SurfaceStiffness K(stretched, reference, *law);
    const Vectors                 b = smooth_field(stretched, 1.1);
    for (const double dt_m : {1e-1, 1e-6})
      {
        front::ImplicitSolveInfo info;
        const Vectors k_dx = front::stiffness_times_shifted_solution<3>(
          K,
          b,
          std::vector<double>(b.size(), dt_m),
          info,
          1e-12);
        ok &= check("dt m = " + sci(dt_m, 0) + ": converged", info.converged);
        // dX = dt m (b - K dX); then (I / (dt m) + K) dX - b = 0.
        Vectors dx(b.size());
        for (unsigned int i = 0; i < b.size(); ++i)
          dx[i] = dt_m * (b[i] - k_dx[i]);
        Vectors k_dx_again;
        K.vmult(dx, k_dx_again);
        Vectors residual(b.size());
        for (unsigned int i = 0; i < b.size(); ++i)
          residual[i] = dx[i] / dt_m + k_dx_again[i] - b[i];
        ok &= check("dt m = " + sci(dt_m, 0) + ": residual below 1e-10",
                    norm(residual) <= 1e-10 * norm(b));
        if (dt_m < 1e-3)
          {
            // K dX = dt m K b (1 + O(dt m |K|)): relative 1e-6 |K| here.
            Vectors k_b;
            K.vmult(b, k_b);
            Vectors difference(b.size());
            for (unsigned int i = 0; i < b.size(); ++i)
              difference[i] = k_dx[i] - dt_m * k_b[i];
            ok &= check("dt m = 1e-06: K dX = dt m K b to 1e-4 ("
                          + sci(norm(difference) / norm(k_dx)) + ")",
                        norm(difference) <= 1e-4 * norm(k_dx));
          }
      }
  }
  return ok ? 0 : 1;
}
