// capsule_bim: independent boundary-integral reference solver for a 2D elastic
// capsule (a ring membrane) in unbounded simple shear Stokes flow, viscosity
// ratio 1. Standard library only, so that it shares no code with cellfront.
// Documentation, accuracy and results: doc/capsule_bim.md.
//
//   g++ -O2 -std=c++17 -o capsule_bim tools/capsule_bim.cc
//   capsule_bim --law hookean --G 0.4 --N 256 --dt 1e-3 --end 8 --sample 0.25
//   capsule_bim --self-test

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <vector>

namespace
{
  constexpr double pi = 3.14159265358979323846;

  enum class Law
  {
    hookean,
    neo_hookean,
    skalak
  };

  enum class Quadrature
  {
    point,
    linear
  };

  struct Parameters
  {
    Law        law    = Law::hookean;
    double     G      = 0.4; // mu k R / E
    double     C      = 1.;  // Skalak area-dilatation parameter
    int        N      = 256;
    double     dt     = 1e-3;
    double     end    = 8.;
    double     sample = 0.25;
    Quadrature quad   = Quadrature::linear;
    // E = 1/G; the self-test sets it directly to reach E = 0.
    double E = 1. / 0.4;
  };

  const char *
  law_name(const Law law)
  {
    switch (law)
      {
        case Law::hookean:
          return "hookean";
        case Law::neo_hookean:
          return "neo-hookean";
        case Law::skalak:
          return "skalak";
      }
    return "?";
  }

  // Tension of a segment at stretch eps (the laws of cellfront's front/).
  double
  tension(const Parameters &p, const double eps)
  {
    switch (p.law)
      {
        case Law::hookean:
          return p.E * (eps - 1.);
        case Law::neo_hookean:
          return p.E * (eps * eps * eps - 1.) / std::pow(eps, 1.5);
        case Law::skalak:
          return p.E * (1. + p.C) * eps * (eps * eps - 1.);
      }
    return 0.;
  }

  double
  tension_derivative(const Parameters &p, const double eps)
  {
    switch (p.law)
      {
        case Law::hookean:
          return p.E;
        case Law::neo_hookean:
          return p.E * 1.5 * (std::sqrt(eps) + std::pow(eps, -2.5));
        case Law::skalak:
          return p.E * (1. + p.C) * (3. * eps * eps - 1.);
      }
    return 0.;
  }

  struct Vec
  {
    double x = 0., y = 0.;
  };

  inline Vec
  operator+(const Vec a, const Vec b)
  {
    return {a.x + b.x, a.y + b.y};
  }
  inline Vec
  operator-(const Vec a, const Vec b)
  {
    return {a.x - b.x, a.y - b.y};
  }
  inline Vec
  operator*(const double s, const Vec a)
  {
    return {s * a.x, s * a.y};
  }
  inline double
  dot(const Vec a, const Vec b)
  {
    return a.x * b.x + a.y * b.y;
  }

  using Shape = std::vector<Vec>;

  // Stokeslet G(r) . f = -ln|r| f + r (r . f) / |r|^2.
  inline Vec
  stokeslet(const Vec r, const Vec f)
  {
    const double r2 = dot(r, r);
    const double a  = dot(r, f) / r2;
    const double lg = -0.5 * std::log(r2);
    return {lg * f.x + a * r.x, lg * f.y + a * r.y};
  }

  // Guards for the limits of the antiderivatives below at Q = u^2 + q^2 = 0
  // (target at a segment end): x ln Q -> 0 when x vanishes with Q.
  inline double
  xlog(const double x, const double Q)
  {
    return x == 0. ? 0. : x * std::log(Q);
  }
  // q atan(u/q), even in q and 0 at q = 0.
  inline double
  qatan(const double u, const double q)
  {
    return std::abs(q) * std::atan2(u, std::abs(q));
  }

  // Exact integral over a straight segment P + s t, s in [0, l], of the
  // Stokeslet at target x times the hat weights (1 - s/l) and s/l, applied to
  // the densities f0, f1 at its ends. For segments near the target, where
  // Gauss quadrature would lose accuracy (and at the log singularity).
  Vec
  segment_exact(const Vec    x,
                const Vec    P,
                const Vec    t,
                const double l,
                const Vec    f0,
                const Vec    f1)
  {
    const Vec    n{-t.y, t.x};
    const Vec    r0 = x - P;
    const double p  = dot(r0, t);
    const double q  = dot(r0, n);
    // With u = p - s: A = int g ds = [Phi0] over u in [p - l, p],
    // B = int g s ds = p A - [Phi1].
    struct Moments
    {
      double A, B;
    };
    const auto integrate = [&](auto phi0, auto phi1) {
      const double u1 = p, u0 = p - l;
      const double Q1 = u1 * u1 + q * q, Q0 = u0 * u0 + q * q;
      const double A = phi0(u1, Q1) - phi0(u0, Q0);
      return Moments{A, p * A - (phi1(u1, Q1) - phi1(u0, Q0))};
    };
    const Moments lg = integrate(
      [&](double u, double Q) {
        return 0.5 * xlog(u, Q) - u + qatan(u, q);
      },
      [&](double, double Q) {
        return 0.25 * (xlog(Q, Q) - Q);
      });
    const Moments tt = integrate(
      [&](double u, double) {
        return u - qatan(u, q);
      },
      [&](double u, double Q) {
        return 0.5 * u * u - 0.5 * xlog(q * q, Q);
      });
    const Moments tn = integrate(
      [&](double, double Q) {
        return 0.5 * xlog(q, Q);
      },
      [&](double u, double) {
        return q * (u - qatan(u, q));
      });
    // g_tt + g_nn = 1.
    const Moments nn{l - tt.A, 0.5 * l * l - tt.B};

    Vec        result;
    const auto add = [&](const Vec    f,
                         const double wlg,
                         const double wtt,
                         const double wtn,
                         const double wnn) {
      const double ft = dot(f, t), fn = dot(f, n);
      result = result + (-wlg) * f + (wtt * ft + wtn * fn) * t
               + (wtn * ft + wnn * fn) * n;
    };
    // Hat weights: int g (1 - s/l) = A - B/l, int g s/l = B/l.
    add(f0, lg.A - lg.B / l, tt.A - tt.B / l, tn.A - tn.B / l, nn.A - nn.B / l);
    add(f1, lg.B / l, tt.B / l, tn.B / l, nn.B / l);
    return result;
  }

  class Capsule
  {
  public:
    explicit Capsule(const Parameters &prm)
      : p(prm)
    {
      initial     = circle(p.N);
      const int N = p.N;
      L.resize(N);
      for (int k = 0; k < N; ++k)
        {
          const Vec s = initial[(k + 1) % N] - initial[k];
          L[k]        = std::sqrt(dot(s, s));
        }
    }

    static Shape
    circle(const int N)
    {
      Shape x(N);
      for (int k = 0; k < N; ++k)
        x[k] = {std::cos(2. * pi * k / N), std::sin(2. * pi * k / N)};
      return x;
    }

    // Membrane velocity u = u_inf + (1/4 pi mu) int G . f ds, mu = k = 1.
    void
    velocity(const Shape &x, Shape &u) const
    {
      const int N = p.N;
      seg_l.resize(N);
      seg_t.resize(N);
      force.resize(N);
      for (int k = 0; k < N; ++k)
        {
          const Vec s = x[(k + 1) % N] - x[k];
          seg_l[k]    = std::sqrt(dot(s, s));
          seg_t[k]    = (1. / seg_l[k]) * s;
        }
      // F_k = T_k t_k - T_{k-1} t_{k-1}: force of the membrane on the fluid
      // at node k, exactly as cellfront's nodal forces.
      for (int k = 0; k < N; ++k)
        force[k] = Vec{};
      if (p.E != 0.)
        for (int k = 0; k < N; ++k)
          {
            const Vec f        = tension(p, seg_l[k] / L[k]) * seg_t[k];
            force[k]           = force[k] + f;
            force[(k + 1) % N] = force[(k + 1) % N] - f;
          }

      u.resize(N);
      for (int j = 0; j < N; ++j)
        {
          const Vec d
            = p.quad == Quadrature::point ? point_sum(x, j) : linear_sum(x, j);
          u[j] = Vec{x[j].y, 0.} + (1. / (4. * pi)) * d;
        }
    }

    // Diagnostics of the polygon.
    struct Shape_measures
    {
      double area, D, theta_over_pi, D_taylor, D_taylor_markers, max_stretch,
        min_stretch;
    };

    Shape_measures
    measure(const Shape &x) const
    {
      const int N = p.N;
      // Area, centroid and second moments of the polygon (triangles from the
      // origin, exact for a polygon), then shifted to the centroid.
      double A = 0., cx = 0., cy = 0., Ixx = 0., Iyy = 0., Ixy = 0.;
      for (int k = 0; k < N; ++k)
        {
          const Vec    a = x[k], b = x[(k + 1) % N];
          const double c = a.x * b.y - b.x * a.y;
          A += 0.5 * c;
          cx += c * (a.x + b.x) / 6.;
          cy += c * (a.y + b.y) / 6.;
          Ixx += c * (a.x * a.x + a.x * b.x + b.x * b.x) / 12.;
          Iyy += c * (a.y * a.y + a.y * b.y + b.y * b.y) / 12.;
          Ixy += c * (2. * a.x * a.y + a.x * b.y + b.x * a.y + 2. * b.x * b.y)
                 / 24.;
        }
      cx /= A;
      cy /= A;
      Ixx -= A * cx * cx;
      Iyy -= A * cy * cy;
      Ixy -= A * cx * cy;
      // Principal moments l1 >= l2 of int (x - c)(x - c)^T dA; an ellipse of
      // semi-axes a, b has l1 = pi a^3 b / 4, l2 = pi a b^3 / 4.
      const double mean = 0.5 * (Ixx + Iyy);
      const double dev  = std::hypot(0.5 * (Ixx - Iyy), Ixy);
      const double l1 = mean + dev, l2 = mean - dev;
      const double a = std::pow(16. * l1 * l1 * l1 / (pi * pi * l2), 0.125);
      const double b = std::pow(16. * l2 * l2 * l2 / (pi * pi * l1), 0.125);
      // The major axis is undefined for a circle: theta = nan there.
      const double theta = dev > 1e-13 * mean ?
                             0.5 * std::atan2(2. * Ixy, Ixx - Iyy) / pi :
                             std::nan("");

      std::vector<double> r2(N);
      int                 kmax = 0, kmin = 0;
      double              smax = 0., smin = 1e300;
      for (int k = 0; k < N; ++k)
        {
          r2[k] = (x[k].x - cx) * (x[k].x - cx) + (x[k].y - cy) * (x[k].y - cy);
          kmax  = r2[k] > r2[kmax] ? k : kmax;
          kmin  = r2[k] < r2[kmin] ? k : kmin;
          const Vec    s = x[(k + 1) % N] - x[k];
          const double e = std::sqrt(dot(s, s)) / L[k];
          smax           = std::max(smax, e);
          smin           = std::min(smin, e);
        }
      // The extremes of the membrane lie between markers: the vertex of the
      // parabola in r^2 through the extreme marker and its neighbours removes
      // most of the sampling error of the plain marker extremes.
      const auto vertex = [&](const int k) {
        const double ym = r2[(k + N - 1) % N], y0 = r2[k], yp = r2[(k + 1) % N];
        const double d = ym - 2. * y0 + yp;
        return std::sqrt(d != 0. ? y0 - (yp - ym) * (yp - ym) / (8. * d) : y0);
      };
      const double Lm = vertex(kmax), Bm = vertex(kmin);
      const double Lr = std::sqrt(r2[kmax]), Br = std::sqrt(r2[kmin]);
      return {A,
              (a - b) / (a + b),
              theta,
              (Lm - Bm) / (Lm + Bm),
              (Lr - Br) / (Lr + Br),
              smax,
              smin};
    }

    const Parameters p;
    Shape            initial;

  private:
    // Point forces at the nodes; self term: the Stokeslet integrated
    // analytically over node j's dual arc (two half segments) with the
    // constant density F_j / (a + b).
    Vec
    point_sum(const Shape &x, const int j) const
    {
      const int N = p.N;
      Vec       sum;
      for (int k = 0; k < N; ++k)
        if (k != j)
          sum = sum + stokeslet(x[j] - x[k], force[k]);
      const int    jm = (j + N - 1) % N;
      const double a = 0.5 * seg_l[jm], b = 0.5 * seg_l[j];
      const Vec    f  = (1. / (a + b)) * force[j];
      const Vec    t0 = seg_t[jm], t1 = seg_t[j];
      const double lg = -(a * std::log(a) - a + b * std::log(b) - b);
      return sum + lg * f + (a * dot(t0, f)) * t0 + (b * dot(t1, f)) * t1;
    }

    // Force density phi_k = F_k / dual length at the nodes, linear on every
    // segment. Segment integrals: exact within 5 segment lengths of the
    // target, else 4-point Gauss up to 15 lengths and 3-point beyond (relative
    // error per segment about 1e-9 at the switches, falling as d^-2n).
    Vec
    linear_sum(const Shape &x, const int j) const
    {
      struct Rule
      {
        int                   n;
        std::array<double, 4> x, w;
      };
      static constexpr Rule g3{3,
                               {0.1127016653792583, 0.5, 0.8872983346207417},
                               {5. / 18., 8. / 18., 5. / 18.}};
      static constexpr Rule g4{4,
                               {0.0694318442029737,
                                0.3300094782075719,
                                0.6699905217924281,
                                0.9305681557970263},
                               {0.1739274225687269,
                                0.3260725774312731,
                                0.3260725774312731,
                                0.1739274225687269}};
      const int             N = p.N;
      Vec                   sum;
      for (int k = 0; k < N; ++k)
        {
          const int    k1   = (k + 1) % N;
          const double l    = seg_l[k];
          const Vec    phi0 = (2. / (seg_l[(k + N - 1) % N] + l)) * force[k];
          const Vec    phi1 = (2. / (l + seg_l[k1])) * force[k1];
          const Vec    m    = 0.5 * (x[k] + x[k1]) - x[j];
          const double d2   = dot(m, m) / (l * l);
          if (d2 < 25.)
            {
              sum = sum + segment_exact(x[j], x[k], seg_t[k], l, phi0, phi1);
              continue;
            }
          const Rule &r = d2 < 225. ? g4 : g3;
          for (int g = 0; g < r.n; ++g)
            {
              const double s = r.x[g];
              const Vec    y = x[k] + (s * l) * seg_t[k];
              sum            = sum
                    + (r.w[g] * l)
                        * stokeslet(x[j] - y, (1. - s) * phi0 + s * phi1);
            }
        }
      return sum;
    }

    std::vector<double>         L; // reference lengths
    mutable std::vector<double> seg_l;
    mutable std::vector<Vec>    seg_t, force;
  };

  struct Sample
  {
    double                  t;
    Capsule::Shape_measures m;
  };

  // Classical RK4 from the circle; calls `out` every `sample` time units.
  // Throws if the membrane degenerates (time step beyond stability).
  template <typename Out>
  void
  run(const Parameters &p, Out out)
  {
    Capsule      cap(p);
    Shape        x          = cap.initial, k1, k2, k3, k4, tmp(p.N);
    const int    n_steps    = static_cast<int>(std::lround(p.end / p.dt));
    const int    per_sample = static_cast<int>(std::lround(p.sample / p.dt));
    const double A0         = cap.measure(x).area;
    const auto   stage      = [&](const Shape &k, const double h) {
      for (int i = 0; i < p.N; ++i)
        tmp[i] = x[i] + h * k[i];
    };
    {
      auto m = cap.measure(x);
      m.area /= A0;
      out(Sample{0., m});
    }
    for (int n = 1; n <= n_steps; ++n)
      {
        cap.velocity(x, k1);
        stage(k1, 0.5 * p.dt);
        cap.velocity(tmp, k2);
        stage(k2, 0.5 * p.dt);
        cap.velocity(tmp, k3);
        stage(k3, p.dt);
        cap.velocity(tmp, k4);
        for (int i = 0; i < p.N; ++i)
          x[i] = x[i] + (p.dt / 6.) * (k1[i] + 2. * k2[i] + 2. * k3[i] + k4[i]);
        if (n % per_sample == 0 || n == n_steps)
          {
            auto m = cap.measure(x);
            m.area /= A0;
            if (!std::isfinite(m.D) || m.max_stretch > 20.
                || m.min_stretch < 0.05)
              throw std::runtime_error(
                "membrane degenerated at t = " + std::to_string(n * p.dt)
                + " (numerical instability: reduce --dt)");
            out(Sample{n * p.dt, m});
          }
      }
  }

  // Largest stable RK4 step, estimated from the fastest tangential mode
  // (alternating node displacements) of a circle: rate ~ 0.063 T'(eps) N.
  double
  stable_dt_estimate(const Parameters &p, const double eps_max)
  {
    const double Tp = tension_derivative(p, eps_max);
    return Tp > 0. ? 2.78 / (0.063 * Tp * p.N) : 1e300;
  }

  int
  self_test()
  {
    bool ok = true;
    // Zero elasticity: affine advection by F = [[1, t], [0, 1]] keeps the area
    // moments of the regular polygon exact, so D = t / sqrt(4 + t^2).
    {
      Parameters p;
      p.E      = 0.;
      p.N      = 64;
      p.dt     = 1e-2;
      p.end    = 1.;
      p.sample = 1.;
      double D = -1.;
      run(p, [&](const Sample &s) {
        D = s.m.D;
      });
      const double exact = 1. / std::sqrt(5.);
      const bool   pass  = std::abs(D - exact) < 1e-6;
      std::printf("zero elasticity: D(1) = %.12f, exact %.12f: %s\n",
                  D,
                  exact,
                  pass ? "ok" : "FAILED");
      ok = ok && pass;
    }
    // Stiff limit, G = 1e-4 (Hookean). A ring that only resists stretching is
    // not rigid-like: at fixed area it deforms at nearly fixed perimeter, with
    // D ~ G^(1/3) (about 0.05 here), so D < 1e-3 would be wrong. Check the
    // inextensibility instead, and that D stays far below the affine 0.447.
    {
      Parameters p;
      p.G      = 1e-4;
      p.E      = 1. / p.G;
      p.N      = 32;
      p.end    = 1.;
      p.dt     = p.end / std::ceil(2. * p.end / stable_dt_estimate(p, 1.));
      p.sample = p.end;
      Capsule::Shape_measures m{};
      run(p, [&](const Sample &s) {
        m = s.m;
      });
      const double strain = std::max(m.max_stretch - 1., 1. - m.min_stretch);
      const bool   pass   = strain < 5e-3 && m.D < 0.1;
      std::printf("stiff limit (Hookean G = 1e-4, N = 32): max |eps - 1| = "
                  "%.2e (< 5e-3), D(1) = %.4f (< 0.1): %s\n",
                  strain,
                  m.D,
                  pass ? "ok" : "FAILED");
      ok = ok && pass;
    }
    // Stokes flow conserves the area; the discrete drift measures the
    // quadrature error (6e-5 at N = 64 by t = 1 when this was written).
    {
      Parameters p;
      p.G      = 0.4;
      p.E      = 1. / p.G;
      p.N      = 64;
      p.end    = 1.;
      p.sample = 1.;
      Capsule::Shape_measures m{};
      run(p, [&](const Sample &s) {
        m = s.m;
      });
      const bool pass = std::abs(m.area - 1.) < 2e-4 && m.D > 0.4;
      std::printf("area (Hookean G = 0.4, N = 64): |A(1)/A(0) - 1| = %.2e "
                  "(< 2e-4), D(1) = %.4f: %s\n",
                  std::abs(m.area - 1.),
                  m.D,
                  pass ? "ok" : "FAILED");
      ok = ok && pass;
    }
    std::printf("capsule_bim self-test: %s\n", ok ? "OK" : "FAILED");
    return ok ? 0 : 1;
  }

  [[noreturn]] void
  fail(const std::string &msg)
  {
    std::fprintf(stderr, "capsule_bim: %s\n", msg.c_str());
    std::exit(1);
  }

  void
  usage(FILE *f)
  {
    std::fprintf(
      f,
      "usage: capsule_bim [--law hookean|neo-hookean|skalak] [--G g] [--C c]\n"
      "                   [--N n] [--dt dt] [--end t] [--sample dt_out]\n"
      "                   [--quad linear|point]\n"
      "       capsule_bim --self-test\n"
      "2D capsule in unbounded simple shear (Stokes, viscosity ratio 1),\n"
      "boundary-integral method; CSV of D(t) on stdout (doc/capsule_bim.md).\n"
      "  --law     membrane law (default hookean)\n"
      "  --G       mu k R / E, 1e-6 <= G <= 100 (default 0.4)\n"
      "  --C       Skalak area-dilatation parameter, -1 < C <= 1e4 "
      "(default 1)\n"
      "  --N       markers, 8 <= N <= 8192 (default 256)\n"
      "  --dt      RK4 step, 0 < dt <= 0.1 (default 1e-3)\n"
      "  --end     final time, 0 < end <= 1e4, a multiple of dt (default 8)\n"
      "  --sample  output interval, a multiple of dt (default 0.25)\n"
      "  --quad    linear: linear force density, exact near-field segment\n"
      "            integrals (default); point: point forces with an analytic\n"
      "            self term\n");
  }

  double
  parse_double(const std::string &opt,
               const char        *s,
               const double       lo,
               const double       hi,
               const bool         lo_open,
               const std::string &range)
  {
    char        *end = nullptr;
    const double v   = std::strtod(s, &end);
    if (end == s || *end != '\0' || !std::isfinite(v) || v > hi
        || (lo_open ? v <= lo : v < lo))
      fail("option " + opt + " = '" + s + "' is invalid: allowed " + range);
    return v;
  }

  // A multiple of dt to within rounding of the decimal input.
  bool
  multiple_of(const double a, const double dt)
  {
    const double n = std::round(a / dt);
    return n >= 1. && std::abs(a - n * dt) <= 1e-9 * a;
  }
} // namespace

int
main(int argc, char **argv)
{
  Parameters p;
  bool       have_C = false;
  for (int i = 1; i < argc; ++i)
    {
      const std::string opt = argv[i];
      if (opt == "--self-test")
        {
          if (argc != 2)
            fail("--self-test takes no other option");
          return self_test();
        }
      if (opt == "--help" || opt == "-h")
        {
          usage(stdout);
          return 0;
        }
      if (i + 1 >= argc)
        fail("option " + opt + " needs a value (see --help)");
      const char *v = argv[++i];
      if (opt == "--law")
        {
          const std::string s = v;
          if (s == "hookean")
            p.law = Law::hookean;
          else if (s == "neo-hookean")
            p.law = Law::neo_hookean;
          else if (s == "skalak")
            p.law = Law::skalak;
          else
            fail("option --law = '" + s
                 + "' is invalid: allowed hookean, neo-hookean, skalak");
        }
      else if (opt == "--quad")
        {
          const std::string s = v;
          if (s == "linear")
            p.quad = Quadrature::linear;
          else if (s == "point")
            p.quad = Quadrature::point;
          else
            fail("option --quad = '" + s
                 + "' is invalid: allowed linear, point");
        }
      else if (opt == "--G")
        p.G = parse_double(opt, v, 1e-6, 100., false, "1e-6 <= G <= 100");
      else if (opt == "--C")
        {
          p.C    = parse_double(opt, v, -1., 1e4, true, "-1 < C <= 1e4");
          have_C = true;
        }
      else if (opt == "--N")
        {
          char      *end = nullptr;
          const long n   = std::strtol(v, &end, 10);
          if (end == v || *end != '\0' || n < 8 || n > 8192)
            fail("option --N = '" + std::string(v)
                 + "' is invalid: allowed an integer, 8 <= N <= 8192");
          p.N = static_cast<int>(n);
        }
      else if (opt == "--dt")
        p.dt = parse_double(opt, v, 0., 0.1, true, "0 < dt <= 0.1");
      else if (opt == "--end")
        p.end = parse_double(opt, v, 0., 1e4, true, "0 < end <= 1e4");
      else if (opt == "--sample")
        p.sample = parse_double(opt, v, 0., 1e4, true, "0 < sample <= 1e4");
      else
        fail("unknown option '" + opt + "' (see --help)");
    }
  if (have_C && p.law != Law::skalak)
    fail("option --C applies to --law skalak only");
  const auto g = [](const double v) {
    char buf[32];
    std::snprintf(buf, sizeof(buf), "%g", v);
    return std::string(buf);
  };
  if (!multiple_of(p.end, p.dt))
    fail("option --end = " + g(p.end)
         + " is invalid: allowed a positive multiple of --dt = " + g(p.dt));
  if (!multiple_of(p.sample, p.dt) || p.sample > p.end * (1. + 1e-12))
    fail("option --sample = " + g(p.sample)
         + " is invalid: allowed a positive multiple of --dt = " + g(p.dt)
         + ", at most --end = " + g(p.end));
  p.E = 1. / p.G;
  if (p.dt > stable_dt_estimate(p, 1.))
    std::fprintf(stderr,
                 "capsule_bim: warning: --dt %g is above the estimated RK4 "
                 "stability limit %.2g at N = %d\n",
                 p.dt,
                 stable_dt_estimate(p, 1.),
                 p.N);

  std::printf("# capsule_bim: 2D capsule in unbounded simple shear, BIM, "
              "viscosity ratio 1\n");
  std::printf("# law=%s G=%g", law_name(p.law), p.G);
  if (p.law == Law::skalak)
    std::printf(" C=%g", p.C);
  std::printf(" N=%d dt=%g end=%g quad=%s\n",
              p.N,
              p.dt,
              p.end,
              p.quad == Quadrature::linear ? "linear" : "point");
  std::printf("# D, theta: equivalent ellipse of the area moments; D_taylor "
              "= (L - B)/(L + B), L, B the largest and smallest distance of "
              "the membrane from the centroid (parabolic vertex through the "
              "extreme marker and its neighbours; D_taylor_markers: the plain "
              "marker extremes); area relative to t = 0; extreme stretches\n");
  std::printf("t,D,theta_over_pi,D_taylor,D_taylor_markers,area_ratio,"
              "max_stretch,min_stretch\n");
  try
    {
      run(p, [](const Sample &s) {
        std::printf("%.6g,%.10f,%.10f,%.10f,%.10f,%.12f,%.8f,%.8f\n",
                    s.t,
                    s.m.D,
                    s.m.theta_over_pi,
                    s.m.D_taylor,
                    s.m.D_taylor_markers,
                    s.m.area,
                    s.m.max_stretch,
                    s.m.min_stretch);
        std::fflush(stdout);
      });
    }
  catch (const std::exception &e)
    {
      std::fprintf(stderr, "capsule_bim: %s\n", e.what());
      return 2;
    }
  return 0;
}
