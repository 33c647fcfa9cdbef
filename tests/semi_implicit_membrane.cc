// The stiffness of the semi-implicit membrane force in 2D
// (front::SegmentStiffness, with a bond's front::PointSpring, solved by
// front::stiffness_times_shifted_solution) against central differences
// of the explicit nodal forces: for a stretched front (every segment in
// tension, so nothing is clipped) K dX must equal -dF/dX . dX, with and
// without a bond spring, K dX must sum to zero (K annihilates translations),
// and the solve must satisfy its own system (I / (dt m) + K) dX = b.
#include <cellfront/front/front.h>
#include <cellfront/front/initial_shapes.h>
#include <cellfront/front/neo_hookean.h>
#include <cellfront/front/segment_stiffness.h>
#include <cellfront/front/semi_implicit_membrane.h>

#include <cmath>

#include "tests.h"

using namespace dealii;
using namespace cellfront;
using cellfront_tests::check;

namespace
{
  double
  norm(const std::vector<Tensor<1, 2>> &v)
  {
    double s = 0;
    for (const auto &x : v)
      s += x.norm_square();
    return std::sqrt(s);
  }

  /// Elastic forces plus the force -S (wa x_a + wb x_b - anchor) of one
  /// spring, shared between its markers.
  std::vector<Tensor<1, 2>>
  forces(const front::Front<2>       &f,
         const front::MembraneLaw    &law,
         const front::PointSpring<2> *spring,
         const Point<2>              &anchor)
  {
    std::vector<Tensor<1, 2>> F;
    front::add_elastic_forces(f, law, F);
    if (spring)
      {
        const auto &x = f.positions();
        Point<2>    p;
        for (const auto &[i, w] : spring->markers)
          p += w * x[i];
        const Tensor<1, 2> pull = -(spring->stiffness * (p - anchor));
        for (const auto &[i, w] : spring->markers)
          F[i] += w * pull;
      }
    return F;
  }
} // namespace

int
main()
{
  bool ok = true;

  const front::NeoHookean law(2.5);
  // An ellipse of 64 markers, stretched by 20% in x and 10% in y from its
  // circular reference: every segment is in tension.
  front::Front<2>       f(front::circle(Point<2>(0.3, 0.7), 1., 64));
  std::vector<Point<2>> x = f.positions();
  for (auto &p : x)
    p = Point<2>(0.3 + 1.2 * (p[0] - 0.3), 0.7 + 1.1 * (p[1] - 0.7));
  f.set_positions(x);

  // A bond-like spring on segment 5, stiffer across than along.
  front::PointSpring<2> spring{{{5, 0.7}, {6, 0.3}}, Tensor<2, 2>()};
  spring.stiffness[0][0] = 40.;
  spring.stiffness[1][1] = 90.;
  spring.stiffness[0][1] = spring.stiffness[1][0] = 15.;
  const Point<2> anchor(0.4, -0.5);

  for (const bool with_spring : {false, true})
    {
      const std::string what = with_spring ? " (with a spring)" : "";
      std::vector<front::PointSpring<2>> springs;
      if (with_spring)
        springs.push_back(spring);
      // A smooth, non-trivial right-hand side.
      std::vector<Tensor<1, 2>> b(f.n_markers());
      for (unsigned int i = 0; i < b.size(); ++i)
        b[i] = Tensor<1, 2>({std::cos(3. * i / 10.), std::sin(7. * i / 10.)});
      // Mobilities varying along the front.
      std::vector<double> dt_m(f.n_markers());
      for (unsigned int i = 0; i < dt_m.size(); ++i)
        dt_m[i] = 0.02 * (1. + 0.5 * std::sin(0.3 * i));
      front::ImplicitSolveInfo         info;
      const front::SegmentStiffness<2> elastic(f, law);
      const std::vector<Tensor<1, 2>>  k_dx
        = front::stiffness_times_shifted_solution<2>(
          front::StiffnessWithSprings<2, front::SegmentStiffness<2>>{elastic,
                                                                     springs},
          b,
          dt_m,
          info,
          1e-12);
      ok &= check("conjugate gradients converged" + what, info.converged);
      // dX from the system itself: dX_i = dt m_i (b_i - (K dX)_i).
      std::vector<Tensor<1, 2>> dx(b.size());
      for (unsigned int i = 0; i < b.size(); ++i)
        dx[i] = dt_m[i] * (b[i] - k_dx[i]);
      // -dF/dX . dX by central differences of the explicit forces.
      const double          eps  = 1e-5 / norm(dx);
      std::vector<Point<2>> plus = x, minus = x;
      for (unsigned int i = 0; i < x.size(); ++i)
        {
          plus[i] += eps * dx[i];
          minus[i] -= eps * dx[i];
        }
      front::Front<2> fp = f, fm = f;
      fp.set_positions(plus);
      fm.set_positions(minus);
      const auto Fp = forces(fp, law, with_spring ? &spring : nullptr, anchor);
      const auto Fm = forces(fm, law, with_spring ? &spring : nullptr, anchor);
      std::vector<Tensor<1, 2>> difference(b.size());
      for (unsigned int i = 0; i < b.size(); ++i)
        difference[i] = k_dx[i] + (Fp[i] - Fm[i]) / (2. * eps);
      // Central differences: O(eps^2 |dX|^2) ~ 1e-10 relative.
      ok &= check("K dX = -dF/dX dX to 1e-7" + what,
                  norm(difference) <= 1e-7 * norm(k_dx));
      if (!with_spring)
        {
          Tensor<1, 2> total;
          for (const auto &v : k_dx)
            total += v;
          ok &= check("K dX sums to zero (1e-12)" + what,
                      total.norm() <= 1e-12 * norm(k_dx));
        }
    }

  // A compressed front (negative tensions): the geometric stiffness is
  // clipped, K stays semidefinite (dX . K dX >= 0) and the solve converges.
  std::vector<Point<2>> shrunk = f.positions();
  for (auto &p : shrunk)
    p = Point<2>(0.3 + 0.6 * (p[0] - 0.3), 0.7 + 0.6 * (p[1] - 0.7));
  front::Front<2> g = f;
  g.set_positions(shrunk);
  front::ImplicitSolveInfo        info;
  std::vector<Tensor<1, 2>>       b(g.n_markers(), Tensor<1, 2>({1., -2.}));
  const std::vector<Tensor<1, 2>> k_dx
    = front::stiffness_times_shifted_solution<2>(
      front::SegmentStiffness<2>(g, law),
      b,
      std::vector<double>(b.size(), 10.),
      info,
      1e-10);
  ok &= check("compressed front: converged", info.converged);
  double dx_k_dx = 0;
  for (unsigned int i = 0; i < b.size(); ++i)
    dx_k_dx += 10. * (b[i] - k_dx[i]) * k_dx[i];
  ok &= check("compressed front: dX . K dX >= 0", dx_k_dx >= 0);

  return ok ? 0 : 1;
}
