// The regularized delta kernels chosen by name (coupling/delta_kernel.h):
// the factory, the continuous properties of each 1D kernel (integral 1,
// first moment 0, support), the discrete grid conditions each one is
// documented to satisfy, and for each kernel the finite-element coupling:
// spreading conserves the total force, interpolation of a linear field is
// exact (the moment correction), spreading is the adjoint of interpolation
// (on a 2D mesh with hanging nodes and on a 3D mesh), and interpolation of a
// smooth field converges as h_e^2 (the second moment of the kernel).
#include <cellfront/coupling/cosine_kernel.h>
#include <cellfront/coupling/delta_coupling.h>
#include <cellfront/coupling/delta_kernel.h>
#include <cellfront/coupling/peskin_kernel.h>
#include <cellfront/coupling/roma_kernel.h>

#include <deal.II/base/function.h>
#include <deal.II/base/mpi.h>
#include <deal.II/base/quadrature_lib.h>

#include <deal.II/grid/grid_generator.h>

#include <deal.II/distributed/tria.h>

#include <deal.II/dofs/dof_tools.h>

#include <deal.II/fe/fe_q.h>
#include <deal.II/fe/fe_system.h>

#include <deal.II/numerics/vector_tools.h>

#include <cctype>
#include <limits>
#include <map>

#include "tests.h"

using namespace dealii;
using namespace cellfront;

using cellfront_tests::check;
using cellfront_tests::sci;

std::string
fixed(const double x, const int decimals)
{
  char s[64];
  std::snprintf(s, sizeof(s), "%.*f", decimals, x);
  return s;
}

std::vector<std::string>
split(const std::string &names)
{
  std::vector<std::string> result;
  std::size_t              begin = 0;
  while (true)
    {
      const std::size_t end = names.find('|', begin);
      result.push_back(names.substr(begin, end - begin));
      if (end == std::string::npos)
        return result;
      begin = end + 1;
    }
}

/// Composite 8-point Gauss quadrature over [a, b] in n equal pieces.
template <typename F>
double
integrate(const F &f, const double a, const double b, const unsigned int n)
{
  const QGauss<1> gauss(8);
  const double    width = (b - a) / n;
  double          sum   = 0;
  for (unsigned int i = 0; i < n; ++i)
    for (unsigned int q = 0; q < gauss.size(); ++q)
      sum += width * gauss.weight(q) * f(a + width * (i + gauss.point(q)[0]));
  return sum;
}

/// The second moment of phi = delta_1: int x^2 phi(x) dx.
double
second_moment(const coupling::DeltaKernel &kernel)
{
  const double S = kernel.support(1.);
  return integrate(
    [&](const double x) {
      return x * x * kernel.value(x, 1.);
    },
    -S,
    S,
    std::lround(32 * S));
}

bool
continuous_properties(const coupling::DeltaKernel &kernel)
{
  const std::string name = kernel.name();
  bool              ok   = true;
  std::cout << name
            << ": M2 = int x^2 phi(x) dx = " << sci(second_moment(kernel), 7)
            << std::endl;
  for (const double h : {1., 0.3})
    {
      const std::string at = name + ", h = " + fixed(h, 1) + ": ";
      const double      S  = kernel.support(h);
      // Pieces of width h/16: the kinks of the piecewise formulas (at
      // multiples of h/2) are piece boundaries, so the quadrature is exact
      // to round-off.
      const unsigned int n  = std::lround(2 * S / (h / 16));
      const double       I0 = integrate(
        [&](const double r) {
          return kernel.value(r, h);
        },
        -S,
        S,
        n);
      const double I1 = integrate(
        [&](const double r) {
          return r * kernel.value(r, h);
        },
        -S,
        S,
        n);
      const double I2 = integrate(
        [&](const double r) {
          return r * r * kernel.value(r, h);
        },
        -S,
        S,
        n);
      ok &= check(at + "integral = 1 (1e-12)", std::abs(I0 - 1) < 1e-12);
      ok &= check(at + "first moment = 0 (1e-12 h)", std::abs(I1) < 1e-12 * h);
      ok &= check(at + "second moment = M2 h^2 (1e-12 relative)",
                  std::abs(I2 / (h * h) - second_moment(kernel))
                    < 1e-12 * second_moment(kernel));

      // Zero at and beyond the edge of the support, positive inside.
      bool edge = true;
      for (const double r : {S, S * (1 + 1e-12), 1.5 * S, 10 * S})
        edge = edge && kernel.value(r, h) == 0. && kernel.value(-r, h) == 0.;
      ok &= check(at + "zero at and beyond the support " + fixed(S / h, 1)
                    + " h",
                  edge);
      bool positive = true;
      for (unsigned int i = 0; i <= 1000; ++i)
        {
          const double r = S * (1 - 1e-6) * (-1 + 2e-3 * i);
          positive       = positive && kernel.value(r, h) > 0.;
        }
      ok &= check(at + "positive inside the support", positive);
    }
  return ok;
}

/// Which of the discrete conditions on a unit grid hold (to 1e-12, for 1001
/// offsets x in [0, 1]); prints them and returns a summary for comparison
/// with the documentation.
std::string
discrete_conditions(const coupling::DeltaKernel &kernel)
{
  double unity = 0, even = 0, moment = 0;
  double min_squares = std::numeric_limits<double>::max(), max_squares = 0;
  for (unsigned int i = 0; i <= 1000; ++i)
    {
      const double x = 1e-3 * i;
      double       s = 0, s_even = 0, s_moment = 0, s_squares = 0;
      for (int j = -4; j <= 4; ++j)
        {
          const double phi = kernel.value(x - j, 1.);
          s += phi;
          if (j % 2 == 0)
            s_even += phi;
          s_moment += (x - j) * phi;
          s_squares += phi * phi;
        }
      unity       = std::max(unity, std::abs(s - 1));
      even        = std::max(even, std::abs(s_even - 0.5));
      moment      = std::max(moment, std::abs(s_moment));
      min_squares = std::min(min_squares, s_squares);
      max_squares = std::max(max_squares, s_squares);
    }
  const auto yes_no = [](const double deviation) {
    return deviation < 1e-12 ? std::string("yes") :
                               "no (max deviation " + sci(deviation, 1) + ")";
  };
  const std::string at = kernel.name() + ": discrete ";
  std::cout << at << "sum_j phi(x - j) = 1: " << yes_no(unity) << std::endl
            << at << "sum_{j even} phi(x - j) = 1/2: " << yes_no(even)
            << std::endl
            << at << "sum_j (x - j) phi(x - j) = 0: " << yes_no(moment)
            << std::endl;
  const bool constant = max_squares - min_squares < 1e-12;
  std::cout << at << "sum_j phi(x - j)^2 "
            << (constant ? "= " + sci(max_squares, 7) :
                           "not constant (" + sci(min_squares, 2) + " .. "
                             + sci(max_squares, 2) + ")")
            << std::endl;
  return std::string(unity < 1e-12 ? "1" : "0") + (even < 1e-12 ? "1" : "0")
         + (moment < 1e-12 ? "1" : "0") + " "
         + (constant ? fixed(max_squares, 3) : "-");
}

template <int dim>
class LinearVelocity : public Function<dim>
{
public:
  LinearVelocity()
    : Function<dim>(dim)
  {}
  double
  value(const Point<dim> &p, const unsigned int c) const override
  {
    return 1 + c + gradient(p, c) * p;
  }
  Tensor<1, dim>
  gradient(const Point<dim> &, const unsigned int c) const override
  {
    Tensor<1, dim> g;
    for (unsigned int d = 0; d < dim; ++d)
      g[d] = (c == d ? 2. : -1.) / (1 + c + d);
    return g;
  }
};

/// Linear field interpolated exactly with its gradient, total force
/// conserved, adjointness sum_m F_m . U(X_m) = rhs . u.
template <int dim>
bool
coupling_checks(const DoFHandler<dim>                              &dofs,
                const std::vector<Point<dim>>                      &markers,
                const std::shared_ptr<const coupling::DeltaKernel> &kernel,
                const double       kernel_width,
                const std::string &label)
{
  const MPI_Comm comm = dofs.get_communicator();
  IndexSet       relevant;
  DoFTools::extract_locally_relevant_dofs(dofs, relevant);
  AffineConstraints<double> constraints(relevant);
  DoFTools::make_hanging_node_constraints(dofs, constraints);
  constraints.close();

  using VectorType = TrilinosWrappers::MPI::Vector;
  VectorType u_owned(dofs.locally_owned_dofs(), comm);
  VectorTools::interpolate(dofs, LinearVelocity<dim>(), u_owned);
  constraints.distribute(u_owned);
  VectorType u(dofs.locally_owned_dofs(), relevant, comm);
  u = u_owned;

  std::vector<Tensor<1, dim>> F(markers.size());
  Tensor<1, dim>              total_force;
  for (unsigned int m = 0; m < markers.size(); ++m)
    {
      for (unsigned int d = 0; d < dim; ++d)
        F[m][d] = std::sin(1. + m + 2. * d * m);
      total_force += F[m];
    }

  coupling::DeltaCoupling<dim> transfer(
    dofs,
    coupling::DeltaCoupling<dim>::Method::regularized_delta,
    kernel_width,
    4,
    kernel);
  transfer.reinit(markers);
  bool ok = check(label + ": support_radius() = kernel support",
                  transfer.support_radius() == kernel->support(kernel_width));

  std::vector<Tensor<1, dim>> U;
  transfer.interpolate(u, U);
  std::vector<Tensor<2, dim>> G;
  transfer.interpolate_gradient(u, G);
  double max_error = 0, max_gradient_error = 0;
  for (unsigned int m = 0; m < markers.size(); ++m)
    for (unsigned int c = 0; c < dim; ++c)
      {
        max_error
          = std::max(max_error,
                     std::abs(U[m][c]
                              - LinearVelocity<dim>().value(markers[m], c)));
        max_gradient_error = std::max(
          max_gradient_error,
          (G[m][c] - LinearVelocity<dim>().gradient(markers[m], c)).norm());
      }
  ok &= check(label + ": linear velocity interpolated exactly (1e-12)",
              max_error < 1e-12);
  ok &= check(label + ": its gradient interpolated exactly (1e-10)",
              max_gradient_error < 1e-10);

  VectorType rhs(dofs.locally_owned_dofs(), comm);
  transfer.spread(F, constraints, rhs);
  rhs.compress(VectorOperation::add);
  const std::vector<IndexSet> components
    = DoFTools::locally_owned_dofs_per_component(dofs);
  Tensor<1, dim> spread_total;
  for (unsigned int c = 0; c < dim; ++c)
    {
      double s = 0;
      for (const auto i : components[c])
        s += rhs(i);
      spread_total[c] = Utilities::MPI::sum(s, comm);
    }
  ok &= check(label + ": total force conserved (1e-12 relative)",
              (spread_total - total_force).norm()
                < 1e-12 * markers.size() * F[0].norm());

  // Two code paths: marker sums from interpolate(), the global vector
  // product from spread().
  double work_markers = 0, scale = 0;
  for (unsigned int m = 0; m < markers.size(); ++m)
    {
      work_markers += F[m] * U[m];
      scale += F[m].norm() * U[m].norm();
    }
  const double work_fluid = rhs * u_owned;
  ok &= check(label + ": sum F.U(X) = rhs . u (adjoint, 1e-12 relative)",
              std::abs(work_markers - work_fluid) < 1e-12 * scale);
  return ok;
}

class SmoothVelocity : public Function<2>
{
public:
  SmoothVelocity()
    : Function<2>(2)
  {}
  double
  value(const Point<2> &p, const unsigned int c) const override
  {
    return c == 0 ? std::sin(p[0]) * std::cos(p[1]) :
                    std::cos(p[0]) * std::sin(p[1]);
  }
};

/// max_m |U(X_m) - u(X_m)| for u = (sin x cos y, cos x sin y) on a fine
/// uniform Q2 mesh, where the finite-element error is negligible against the
/// regularization error -M2 h_e^2 u.
double
smooth_interpolation_error(
  const DoFHandler<2>                                &dofs,
  const std::vector<Point<2>>                        &markers,
  const std::shared_ptr<const coupling::DeltaKernel> &kernel,
  const double                                        kernel_width)
{
  const MPI_Comm comm = dofs.get_communicator();
  IndexSet       relevant;
  DoFTools::extract_locally_relevant_dofs(dofs, relevant);
  using VectorType = TrilinosWrappers::MPI::Vector;
  const SmoothVelocity exact;
  VectorType           u_owned(dofs.locally_owned_dofs(), comm);
  VectorTools::interpolate(dofs, exact, u_owned);
  VectorType u(dofs.locally_owned_dofs(), relevant, comm);
  u = u_owned;

  coupling::DeltaCoupling<2> transfer(
    dofs,
    coupling::DeltaCoupling<2>::Method::regularized_delta,
    kernel_width,
    4,
    kernel);
  transfer.reinit(markers);
  std::vector<Tensor<1, 2>> U;
  transfer.interpolate(u, U);
  double error = 0;
  for (unsigned int m = 0; m < markers.size(); ++m)
    for (unsigned int c = 0; c < 2; ++c)
      error = std::max(error, std::abs(U[m][c] - exact.value(markers[m], c)));
  return error;
}

std::vector<Point<2>>
circle(const Point<2> &center, const double radius, const unsigned int n)
{
  std::vector<Point<2>> points;
  for (unsigned int i = 0; i < n; ++i)
    {
      const double t = 2 * M_PI * i / n;
      points.emplace_back(center[0] + radius * std::cos(t),
                          center[1] + radius * std::sin(t));
    }
  return points;
}

int
main(int argc, char **argv)
{
  Utilities::MPI::MPI_InitFinalize mpi(argc, argv, 1);
  const MPI_Comm                   comm = MPI_COMM_WORLD;
  bool                             ok   = true;

  // The factory: every listed name, and an unknown one.
  const std::vector<std::string> names = split(coupling::delta_kernel_names());
  std::cout << "kernels: " << coupling::delta_kernel_names() << std::endl;
  for (const auto &name : names)
    ok &= check("create_delta_kernel(\"" + name + "\")->name() round trip",
                coupling::create_delta_kernel(name)->name() == name);
  try
    {
      coupling::create_delta_kernel("gaussian");
      ok &= check("unknown kernel name refused", false);
    }
  catch (const std::exception &e)
    {
      // deal.II wraps the message into lines: compare with whitespace runs
      // collapsed.
      std::string message;
      for (const char c : std::string(e.what()))
        if (!std::isspace(c))
          message += c;
        else if (!message.empty() && message.back() != ' ')
          message += ' ';
      ok &= check("unknown kernel name refused, naming the valid ones",
                  message.find("'gaussian'; the valid names are "
                               + coupling::delta_kernel_names())
                    != std::string::npos);
    }
  ok &= check("cosine: M2 = 4/3 - 8/pi^2 (1e-12 relative)",
              std::abs(second_moment(coupling::CosineKernel())
                       - (4. / 3 - 8 / (M_PI * M_PI)))
                < 1e-12 * (4. / 3 - 8 / (M_PI * M_PI)));
  ok &= check("cosine kernel = the paper's cosine_delta",
              coupling::CosineKernel().value(0.3, 0.7)
                  == coupling::cosine_delta(0.3, 0.7)
                && coupling::CosineKernel().value(-1.1, 0.7)
                     == coupling::cosine_delta(-1.1, 0.7));

  // What each kernel is documented to satisfy on a unit grid: partition of
  // unity, even/odd sums, first moment, constant sum of squares.
  const std::map<std::string, std::string> documented
    = {{"cosine", "110 0.375"},
       {"peskin 4-point", "111 0.375"},
       {"roma 3-point", "101 0.500"}};
  for (const auto &name : names)
    {
      const auto kernel = coupling::create_delta_kernel(name);
      ok &= continuous_properties(*kernel);
      ok &= check(name + ": discrete conditions as documented",
                  discrete_conditions(*kernel) == documented.at(name));
    }

  // The coupling on a 2D mesh with hanging nodes (as in delta_coupling).
  parallel::distributed::Triangulation<2> tria(comm);
  GridGenerator::hyper_cube(tria, 0, 4);
  tria.refine_global(3);
  for (const auto &cell : tria.active_cell_iterators())
    if (cell->is_locally_owned() && cell->center()[0] < 2.)
      cell->set_refine_flag();
  tria.execute_coarsening_and_refinement();
  const FESystem<2> fe(FE_Q<2>(2), 2);
  DoFHandler<2>     dofs(tria);
  dofs.distribute_dofs(fe);
  const auto markers = circle(Point<2>(2.03, 1.96), 0.7, 50);
  for (const auto &name : names)
    ok &= coupling_checks(dofs,
                          markers,
                          coupling::create_delta_kernel(name),
                          4. / 16 / 2,
                          "2D, " + name);

  // And in 3D: a uniform Q1 mesh of the unit cube, markers on a sphere.
  parallel::distributed::Triangulation<3> tria3(comm);
  GridGenerator::hyper_cube(tria3, 0, 1);
  tria3.refine_global(3);
  const FESystem<3> fe3(FE_Q<3>(1), 3);
  DoFHandler<3>     dofs3(tria3);
  dofs3.distribute_dofs(fe3);
  std::vector<Point<3>> markers3;
  for (unsigned int i = 0; i < 6; ++i)
    for (unsigned int j = 0; j < 4; ++j)
      {
        const double t = 2 * M_PI * i / 6, p = M_PI * (j + 0.5) / 4;
        markers3.emplace_back(0.51 + 0.3 * std::sin(p) * std::cos(t),
                              0.48 + 0.3 * std::sin(p) * std::sin(t),
                              0.5 + 0.3 * std::cos(p));
      }
  for (const auto &name : names)
    ok &= coupling_checks(dofs3,
                          markers3,
                          coupling::create_delta_kernel(name),
                          1. / 8 / 2,
                          "3D, " + name);

  // A smooth field at two kernel widths on a fine mesh (h = 1/16): the
  // error is the regularization error, second order in h_e.
  parallel::distributed::Triangulation<2> fine(comm);
  GridGenerator::hyper_cube(fine, 0, 4);
  fine.refine_global(6);
  DoFHandler<2> fine_dofs(fine);
  fine_dofs.distribute_dofs(fe);
  // Since Laplace u = -2 u, the leading error is U - u = -M2 h_e^2 u.
  double max_u = 0;
  for (const auto &X : markers)
    {
      Vector<double> u(2);
      SmoothVelocity().vector_value(X, u);
      max_u = std::max(max_u, u.l2_norm());
    }
  for (const auto &name : names)
    {
      const auto   kernel = coupling::create_delta_kernel(name);
      const double coarse
        = smooth_interpolation_error(fine_dofs, markers, kernel, 0.2);
      const double fine_error
        = smooth_interpolation_error(fine_dofs, markers, kernel, 0.1);
      const double order = std::log2(coarse / fine_error);
      std::cout << name << ": smooth field, max |U(X) - u(X)| at h_e = 0.2: "
                << sci(coarse, 1) << ", at h_e = 0.1: " << sci(fine_error, 1)
                << ", observed order " << fixed(order, 1)
                << "; at h_e = 0.1, error / (M2 h_e^2 max |u(X)|) = "
                << fixed(fine_error / (second_moment(*kernel) * 0.01 * max_u),
                         2)
                << std::endl;
      ok &= check(name
                    + ": smooth field interpolation order >= 1.8 "
                      "(theory 2)",
                  order >= 1.8);
    }
  return ok ? 0 : 1;
}
