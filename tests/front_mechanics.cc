// Membrane mechanics and front geometry against hand-computed values.
#include <cellfront/front/front.h>
#include <cellfront/front/initial_shapes.h>
#include <cellfront/front/neo_hookean.h>

#include "tests.h"

using namespace dealii;
using namespace cellfront;
using cellfront_tests::check;
using cellfront_tests::sci;

int
main()
{
  bool ok = true;

  // Tension law T = Eh (e^3 - 1) / e^(3/2): zero at rest, positive under
  // stretch, negative under compression; e = 2: Eh 7 / 2^(3/2) = 2.4749 Eh.
  const front::NeoHookean law(2.);
  ok &= check("T(1) = 0", std::abs(law.tension(1.)) < 1e-14);
  ok &= check("T(2) = 2 * 7 / 2^1.5 = 4.9497",
              std::abs(law.tension(2.) - 2. * 7. / std::pow(2., 1.5)) < 1e-12);
  ok &= check("T(0.5) < 0", law.tension(0.5) < 0);
  // dT/de against a central difference.
  const double e = 1.3, d = 1e-6;
  ok &= check("dT/de",
              std::abs(law.tension_derivative(e)
                       - (law.tension(e + d) - law.tension(e - d)) / (2 * d))
                < 1e-6);

  // A unit square stretched to side 2: every segment has e = 2 and tension
  // T(2); each corner force is T (t_k - t_{k-1}), of length sqrt(2) T,
  // pointing to the centre.
  front::Front<2> square(
    {Point<2>(0, 0), Point<2>(1, 0), Point<2>(1, 1), Point<2>(0, 1)});
  square.set_positions(
    {Point<2>(0, 0), Point<2>(2, 0), Point<2>(2, 2), Point<2>(0, 2)});
  std::vector<Tensor<1, 2>> f;
  std::vector<double>       tensions;
  front::add_elastic_forces(square, law, f, &tensions);
  const double T = law.tension(2.);
  ok &= check("corner force (0,0) = (T, T)",
              (f[0] - Tensor<1, 2>({T, T})).norm() < 1e-12);
  ok &= check("corner force (2,2) = (-T, -T)",
              (f[2] - Tensor<1, 2>({-T, -T})).norm() < 1e-12);
  Tensor<1, 2> total;
  for (const auto &fk : f)
    total += fk;
  ok &= check("internal forces sum to zero", total.norm() < 1e-12);

  // Clockwise input is reordered counter-clockwise; area, centroid.
  const front::Front<2> cw(
    {Point<2>(0, 0), Point<2>(0, 1), Point<2>(2, 1), Point<2>(2, 0)});
  ok &= check("area of a 2 x 1 rectangle given clockwise = 2",
              std::abs(cw.area() - 2.) < 1e-14);
  ok &= check("centroid (1, 0.5)",
              cw.centroid().distance(Point<2>(1, 0.5)) < 1e-14);

  // Equivalent ellipse of a polygon with its vertices on an ellipse with
  // semi-axes 2, 1 rotated by 30 degrees: D = (2-1)/(2+1) = 1/3 and
  // theta = pi/6 exactly (the polygon is the affine image of a regular one,
  // whose second moments are isotropic), for any number of vertices.
  for (const unsigned int n : {64u, 256u})
    {
      std::vector<Point<2>> x(n);
      const double          c = std::cos(M_PI / 6), s = std::sin(M_PI / 6);
      for (unsigned int k = 0; k < n; ++k)
        {
          const double phi = 2 * M_PI * k / n;
          const double a = 2 * std::cos(phi), b = std::sin(phi);
          x[k] = Point<2>(3 + c * a - s * b, 4 + s * a + c * b);
        }
      const auto m = front::Front<2>(x).ellipse();
      // The errors are round-off: checked, not printed.
      ok &= check("ellipse n = " + std::to_string(n)
                    + ": D = 1/3, theta = pi/6 exact (1e-12)",
                  std::abs(m.D - 1. / 3.) < 1e-12
                    && std::abs(m.theta - M_PI / 6) < 1e-12);
    }

  // Truncated circle: flat chord of length l0 at the given height.
  const auto tc    = front::truncated_circle(5., 1., 1., 0.6, 200);
  double     y_min = 1e9;
  for (const auto &p : tc)
    y_min = std::min(y_min, p[1]);
  ok &= check("truncated circle: bottom at y = 0.6",
              std::abs(y_min - 0.6) < 1e-12);
  const double alpha = std::asin(0.5);
  const double exact = M_PI - alpha + 0.5 * std::sin(2 * alpha); // R = 1
  std::cout << "truncated circle area error (200 markers): "
            << sci(front::Front<2>(tc).area() - exact) << std::endl;
  ok &= check("truncated circle area within 1e-3",
              std::abs(front::Front<2>(tc).area() - exact) < 1e-3);

  // Signed distance and self-intersection.
  const front::Front<2> unit(front::circle(Point<2>(0, 0), 1., 400));
  ok &= check("signed distance inside ~ -0.5",
              std::abs(unit.signed_distance(Point<2>(0.5, 0)) + 0.5) < 1e-4);
  ok &= check("signed distance outside ~ +1",
              std::abs(unit.signed_distance(Point<2>(0, 2)) - 1.) < 1e-4);
  ok &= check("circle does not self-intersect", !unit.self_intersecting());
  front::Front<2> bowtie(
    {Point<2>(0, 0), Point<2>(1, 0), Point<2>(1, 1), Point<2>(0, 1)});
  bowtie.set_positions(
    {Point<2>(0, 0), Point<2>(1, 1), Point<2>(1, 0), Point<2>(0, 1)});
  ok &= check("bow tie self-intersects", bowtie.self_intersecting());

  return ok ? 0 : 1;
}
