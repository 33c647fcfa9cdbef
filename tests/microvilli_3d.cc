// Microvilli of one 3D membrane under prescribed motions (no fluid): the
// sphere cut flat by its contact disk, 118 microvilli spread over it (the
// 2D default's density). The clusters that form are those on the disk,
// unstressed at the equilibrium density; the force of a shifted cell
// against hand-computed values, shared by the triangle's vertices without
// changing the total force or its moment; the bond stiffness that bounds
// the time step against its closed form; the clusters as springs of the
// semi-implicit force against central differences of the forces; rupture
// under a lift at the step the bare kinetics predict; the footprint and
// contact area against the disk.
#include <cellfront/adhesion/ligand_wall.h>
#include <cellfront/adhesion/microvilli.h>
#include <cellfront/core/units.h>
#include <cellfront/front/semi_implicit_membrane.h>
#include <cellfront/front/triangulated_surface.h>

#include <deal.II/base/parameter_handler.h>

#include <cmath>
#include <vector>

#include "adhesion_test_tools.h"
#include "tests.h"

using namespace cellfront;
using namespace dealii;
using cellfront_tests::check;
using cellfront_tests::sci;

namespace
{
  std::vector<Point<3>>
  shifted(const std::vector<Point<3>> &x, const Tensor<1, 3> &shift)
  {
    std::vector<Point<3>> y;
    for (const auto &p : x)
      y.push_back(p + shift);
    return y;
  }
} // namespace

int
main()
{
  bool ok = true;

  // Physical units of Table 1: R = 6.5 um, k = 2000 1/s, mu0 = 0.8 mPa s.
  Units units;
  cellfront_tests::set_table1_units(units);
  const double R = 6.5;      // um per solver length
  const double m = R * 1e-6; // metres per solver length

  const adhesion::BondParameters p; // Table 1, paper spring form
  const adhesion::BondKinetics   kinetics(p);
  const auto   floor       = adhesion::create_ligand_wall<3>("bottom", 1.);
  const double rest_height = 0.6 / R; // l_mv0 + l_b0
  const double l0          = 1.1;     // contact disk diameter / R
  front::TriangulatedSurface membrane
    = front::sphere_on_plane(Point<3>(0, 0, 0), 1., l0, rest_height, 3);
  const auto              reference = membrane.positions();
  const unsigned int      n_mv      = 118;
  adhesion::Microvilli<3> microvilli(membrane,
                                     n_mv,
                                     0.,
                                     kinetics,
                                     *floor,
                                     units);

  // 1. The start: the sites on the flat disk, counted here from their
  //    positions, bond; nothing else does.
  unsigned int on_disk = 0;
  for (const auto &site : front::evenly_spread_points(membrane, n_mv))
    on_disk += front::position(membrane, site)[1] <= rest_height * (1 + 1e-9);
  const double n_eq = kinetics.bonds(kinetics.equilibrium(p.bond_length));
  const auto   s    = microvilli.summary(membrane);
  std::cout << "microvilli: " << microvilli.size()
            << ", bonded at the start: " << s.bonded
            << " (sites on the disk: " << on_disk << "), bonds per cluster "
            << sci(s.bonds / s.bonded, 3) << std::endl;
  ok &= check("118 microvilli", microvilli.size() == n_mv);
  ok &= check("exactly the sites on the contact disk bond",
              s.bonded == on_disk && on_disk > 0);
  ok &= check("each starts at the equilibrium density (1e-10)",
              std::abs(s.bonds / s.bonded - n_eq) < 1e-10 * n_eq);
  ok &= check("the first bonds are unstressed", s.max_force < 1e-20);

  // 2. Force at a shift d = (50, 0, 30) nm: per cluster n_b k_b (l_b - l_b0),
  //    l_b = (k_mv (l_x - l_mv0) + k_b l_b0) / (k_mv + k_b),
  //    l_x = |(d_x, 0.6 um, d_z)|, towards the anchor; a point force in
  //    newtons, no depth spacing.
  const double force_scale = units.stress_scale * m * m; // N per solver force
  {
    const Tensor<1, 3> d({50e-9, 0., 30e-9});
    membrane.set_positions(shifted(reference, d / m));
    std::vector<Tensor<1, 3>> f(membrane.n_vertices());
    microvilli.add_forces(membrane, f.data());
    Tensor<1, 3> total, moment;
    for (unsigned int k = 0; k < f.size(); ++k)
      {
        total += f[k];
        moment += cross_product_3d(membrane.positions()[k], f[k]);
      }
    const double l_x = std::sqrt(d[0] * d[0] + 0.36e-12 + d[2] * d[2]);
    const double l_b = (p.microvillus_stiffness * (l_x - p.microvillus_length)
                        + p.bond_stiffness * p.bond_length)
                       / (p.microvillus_stiffness + p.bond_stiffness);
    const double f_cluster = n_eq * p.bond_stiffness * (l_b - p.bond_length);
    const Tensor<1, 3> expected
      = s.bonded * f_cluster / force_scale
        * Tensor<1, 3>({-d[0] / l_x, -0.6e-6 / l_x, -d[2] / l_x});
    std::cout << "cluster force at a (50, 0, 30) nm shift: "
              << sci(f_cluster * 1e12, 4) << " pN" << std::endl;
    ok &= check("total adhesion force = bonded x hand-computed cluster force "
                "(1e-10)",
                (total - expected).norm() < 1e-10 * expected.norm());
    // Each cluster pulls its base towards an anchor straight below the
    // base's rest position; the moment of the bases' forces about the
    // origin, from those positions, is what the vertex forces must carry.
    Tensor<1, 3> expected_moment;
    for (const auto &site : front::evenly_spread_points(membrane, n_mv))
      {
        const Point<3> b = front::position(membrane, site);
        if (b[1] - d[1] / m <= rest_height * (1 + 1e-9))
          expected_moment += cross_product_3d(b, expected / s.bonded);
      }
    ok &= check("the vertex forces carry the bases' moment (1e-10)",
                (moment - expected_moment).norm()
                  < 1e-10 * expected_moment.norm());

    // 2b. With a load radius a = 1.19 um (the area each microvillus owns)
    //     the same total force, on more vertices; its moment moves by at
    //     most a |F| per cluster (the weights' centre is within a of the
    //     base).
    const double a = 1.19e-6;
    membrane.set_positions(reference);
    adhesion::Microvilli<3>
      spread(membrane, n_mv, 0., kinetics, *floor, units, a);
    membrane.set_positions(shifted(reference, d / m));
    std::vector<Tensor<1, 3>> g(membrane.n_vertices()),
      h(membrane.n_vertices());
    spread.add_forces(membrane, g.data());
    microvilli.add_forces(membrane, h.data());
    Tensor<1, 3> total_g, total_h, moment_g, moment_h;
    unsigned int loaded_g = 0, loaded_h = 0;
    for (unsigned int k = 0; k < g.size(); ++k)
      {
        total_g += g[k];
        total_h += h[k];
        moment_g += cross_product_3d(membrane.positions()[k], g[k]);
        moment_h += cross_product_3d(membrane.positions()[k], h[k]);
        loaded_g += g[k].norm() > 0;
        loaded_h += h[k].norm() > 0;
      }
    std::cout << "load radius 1.19 um: " << loaded_g
              << " vertices carry the bond forces (point forces: " << loaded_h
              << ")" << std::endl;
    ok &= check("load radius: the same total force as point forces (1e-10)",
                (total_g - total_h).norm() < 1e-10 * total_h.norm());
    ok &= check("load radius: spread over more vertices", loaded_g > loaded_h);
    ok &= check("load radius: moment within a |F| per cluster of the points'",
                (moment_g - moment_h).norm() <= (a / m) * total_h.norm());

    // 2c. The bonds as springs for the semi-implicit force (add_springs()):
    //     with point forces K v = -dF/dX v for any vertex displacement v,
    //     against central differences of add_forces() (step 1e-4 nm: the
    //     clusters' own central differences, 1e-4 of the bond length, set
    //     the error, about 1e-8). With a load radius the spring acts on
    //     the patch's mean, so it is exact for a translation of the
    //     membrane (the patch moves with the base), not for any v.
    const auto minus_jacobian_times = [&](const adhesion::Microvilli<3>   &mv,
                                          const std::vector<Tensor<1, 3>> &v) {
      const double          eps   = 1e-13 / m;
      std::vector<Point<3>> plus  = membrane.positions(),
                            minus = membrane.positions();
      for (unsigned int k = 0; k < v.size(); ++k)
        {
          plus[k] += eps * v[k];
          minus[k] -= eps * v[k];
        }
      const auto                here = membrane.positions();
      std::vector<Tensor<1, 3>> fp(v.size()), fm(v.size()), y(v.size());
      membrane.set_positions(plus);
      mv.add_forces(membrane, fp.data());
      membrane.set_positions(minus);
      mv.add_forces(membrane, fm.data());
      membrane.set_positions(here);
      for (unsigned int k = 0; k < v.size(); ++k)
        y[k] = -(fp[k] - fm[k]) / (2. * eps);
      return y;
    };
    const auto springs_times = [&](const adhesion::Microvilli<3>   &mv,
                                   const std::vector<Tensor<1, 3>> &v,
                                   unsigned int                    &n_springs,
                                   unsigned int                    &n_markers) {
      std::vector<front::PointSpring<3>> springs;
      mv.add_springs(membrane, springs);
      n_springs = springs.size();
      n_markers = 0;
      for (const auto &spring : springs)
        n_markers += spring.markers.size();
      std::vector<Tensor<1, 3>> y(v.size());
      front::add_spring_stiffness(springs, v, y);
      return y;
    };
    const auto relative_difference = [](const std::vector<Tensor<1, 3>> &x,
                                        const std::vector<Tensor<1, 3>> &y) {
      double d = 0, n = 0;
      for (unsigned int k = 0; k < x.size(); ++k)
        {
          d += (x[k] - y[k]).norm_square();
          n += y[k].norm_square();
        }
      return std::sqrt(d / n);
    };
    std::vector<Tensor<1, 3>> wave(membrane.n_vertices()),
      translation(membrane.n_vertices(), Tensor<1, 3>({0.3, -1., 0.5}));
    for (unsigned int k = 0; k < wave.size(); ++k)
      wave[k] = Tensor<1, 3>(
        {std::cos(0.7 * k), std::sin(1.3 * k), std::cos(2.1 * k + 0.4)});
    unsigned int n_springs, n_markers;
    const double point_error = relative_difference(
      springs_times(microvilli, wave, n_springs, n_markers),
      minus_jacobian_times(microvilli, wave));
    std::cout << "springs, point forces: " << n_springs << " on " << n_markers
              << " vertices" << std::endl;
    ok &= check("springs: one per bonded cluster, on its triangle's 3 vertices",
                n_springs == s.bonded && n_markers == 3 * s.bonded);
    ok &= check("springs, point forces: K v = -dF/dX v (1e-6)",
                point_error < 1e-6);
    const double patch_error = relative_difference(
      springs_times(spread, translation, n_springs, n_markers),
      minus_jacobian_times(spread, translation));
    std::cout << "springs, load radius: " << n_springs << " on " << n_markers
              << " vertex weights" << std::endl;
    ok &= check("springs, load radius: K t = -dF/dX t for a translation (1e-6)",
                patch_error < 1e-6 && n_springs == s.bonded
                  && n_markers > 3 * s.bonded);
    membrane.set_positions(reference);
  }

  // 3. The stiffness that bounds an explicit step: at rest, along the bond,
  //    n_b k_b k_mv / (k_b + k_mv) (the paper's springs in series, eq. 16
  //    without n_b), none across it (no tension yet).
  {
    const double along = n_eq * p.bond_stiffness * p.microvillus_stiffness
                         / (p.bond_stiffness + p.microvillus_stiffness);
    const double stiffest = microvilli.stiffest(membrane) * force_scale / m;
    std::cout << "stiffest cluster at rest: " << sci(stiffest, 4)
              << " N/m, closed form " << sci(along, 4) << " N/m" << std::endl;
    ok &= check("stiffest cluster = n_b k_b k_mv / (k_b + k_mv) (1e-6)",
                std::abs(stiffest - along) < 1e-6 * along);
  }

  // 4. Lift at v = 0.2 um/ms: every cluster sees l_x = 0.6 um + v t and
  //    breaks when n_b < 1, at the step where the bare kinetics do; back
  //    down, all re-form.
  {
    adhesion::Microvilli<3> lifted(membrane, n_mv, 0., kinetics, *floor, units);
    const double            dt_s = 1e-6, v = 0.2e-3; // [s], [m/s]
    const auto [bare, coupled] = cellfront_tests::lift_rupture_steps(
      kinetics,
      v,
      dt_s,
      [&](const double lx) {
        membrane.set_positions(
          shifted(reference, Tensor<1, 3>({0., lx / m - rest_height, 0.})));
        lifted.advance(membrane, dt_s / units.time_scale);
        return lifted.summary(membrane).bonded == 0;
      });
    std::cout << "lift: all clusters broken after " << coupled
              << " steps, bare kinetics " << bare << " steps" << std::endl;
    ok &= check("lift: rupture at the bare kinetics' step", coupled == bare);
    ok &= check("lift: every cluster broke",
                lifted.summary(membrane).ruptures == s.bonded);
    membrane.set_positions(reference);
    lifted.advance(membrane, dt_s / units.time_scale);
    const auto back = lifted.summary(membrane);
    ok &= check("rebonding: as many clusters re-form as there were",
                back.bonded == s.bonded && back.formed == s.bonded);
  }

  // 5. Footprint and contact: the bonded bases lie on the disk of diameter
  //    l0, so their convex hull is inside it and their z extent within
  //    +-l0/2; the contact area is the flat part, a polygon inscribed in
  //    the disk, whose rim conforms to the triangulation (at 642 vertices
  //    1.2% below pi l0^2 / 4: tests/contact_rim).
  {
    const double disk = M_PI * l0 * l0 / 4.;
    std::cout << "footprint " << sci(s.footprint / disk, 3)
              << " of the disk, contact area " << sci(s.contact / disk, 3)
              << " of it, bonded z in [" << sci(s.near_side, 3) << ", "
              << sci(s.far_side, 3) << "] R" << std::endl;
    ok &= check("footprint inside the disk",
                s.footprint > 0 && s.footprint <= disk);
    ok &= check("bonded bases within the disk's z extent",
                s.near_side >= -l0 / 2 && s.far_side <= l0 / 2
                  && s.near_side < s.far_side);
    ok &= check("contact area: the flat part, inscribed, within 2% of the "
                "disk",
                s.contact <= disk && s.contact > 0.98 * disk);
  }

  std::cout << (ok ? "all checks passed" : "SOME CHECKS FAILED") << std::endl;
  return ok ? 0 : 1;
}
