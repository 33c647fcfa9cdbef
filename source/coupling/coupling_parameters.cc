#include <cellfront/coupling/coupling_parameters.h>
#include <cellfront/coupling/delta_kernel.h>
#include <cellfront/coupling/indicator.h>

namespace cellfront
{
  namespace coupling
  {
    using namespace dealii;

    CouplingParameters::CouplingParameters()
      : ParameterAcceptor("/front coupling")
      , kernel(delta_kernels().default_name())
      , indicator(indicators<2>().default_name())
    {
      add_parameter(
        "method",
        method,
        "regularized delta: the 'kernel' (by default the paper's "
        "eq. 6) as a quadrature over the finite-element cells, "
        "moment-corrected. point evaluation: u_h(X) and point loads, no "
        "regularization.",
        this->prm,
        Patterns::Selection("regularized delta|point evaluation"));
      add_parameter("kernel",
                    kernel,
                    "The 1D regularized delta of 'regularized delta' (its "
                    "tensor product in 2D). "
                      + delta_kernels().help()
                      + " The band, the smoothed indicator and the stress "
                        "probe follow the kernel's support.",
                    this->prm,
                    Patterns::Selection(delta_kernel_names()));
      add_parameter("kernel width factor",
                    kernel_width_factor,
                    "h_e of eq. (6) in units of the velocity node spacing of "
                    "the finest cells, h_cell / degree (Q2: half a cell).",
                    this->prm,
                    Patterns::Double(0.25, 8));
      add_parameter("quadrature points",
                    quadrature_points,
                    "Gauss points per direction and cell for the kernel "
                    "quadrature.",
                    this->prm,
                    Patterns::Integer(1, 10));
      add_parameter(
        "quadrature points in finer cells",
        finer_cell_quadrature_points,
        "Gauss points per direction for the kernel quadrature in the cells "
        "of half the finest band cell or less (the contact zone's, mesh "
        "adaptation/contact levels), where the kernel, sized by the band's "
        "cells, spans many cells and 'quadrature points' per cell sample it "
        "more densely than in the band. 0: 'quadrature points' there too.",
        this->prm,
        Patterns::Integer(0, 10));
      add_parameter("indicator",
                    indicator,
                    "How rho and mu see the cells. " + indicators<2>().help(),
                    this->prm,
                    Patterns::Selection(indicator_names()));
      add_parameter(
        "indicator width factor",
        indicator_width_factor,
        "With indicator = smoothed distance: the half-width of its "
        "transition from cytoplasm to plasma in units of the kernel's support "
        "radius (1: the kernel's reach, 2 h_e with the cosine kernel), a "
        "numerical parameter like the kernel's width. Cells beyond the band "
        "see the transition on their coarser cells when it is wider than "
        "the band.",
        this->prm,
        Patterns::Double(0.25, 4));
      add_parameter("band margin",
                    band_margin,
                    "Finest cells beyond the kernel support kept around every "
                    "front; the mesh is rebuilt when a marker has moved half "
                    "this far.",
                    this->prm,
                    Patterns::Double(0.5, 20));
      add_parameter(
        "conserve area",
        conserve_area,
        "After every step, move the markers of each front along their "
        "normals by one common distance that restores the front's reference "
        "area. The fluids are incompressible, but the interpolated velocity "
        "is divergence-free only to the discretization error, so without "
        "this a front loses about 0.1-1% of its area over a run "
        "(doc/capsule_shear.md, 'Area conservation'). In 3D the same for "
        "the enclosed volume of each membrane (doc/capsule_shear_3d.md).",
        this->prm);
      add_parameter("maximum area change",
                    maximum_area_change,
                    "Stop when a front's area differs from its reference area "
                    "by more than this fraction (with 'conserve area': after "
                    "one step, before the correction, so an unstable step is "
                    "still caught). In 3D: the enclosed volume.",
                    this->prm,
                    Patterns::Double(0, 1));
      add_parameter(
        "membrane force",
        membrane_force_name,
        "explicit: the membrane's elastic forces at X^n are spread, stable "
        "up to dt = c mu h / max dT/deps ('simulation control/membrane "
        "stability constant'). semi-implicit: the elastic forces linearized "
        "about the markers' displacement in the step, (I / (dt m) + K) dX = "
        "F, F* = F - K dX, with K the membrane's stiffness (2D: its "
        "segments'; 3D: its triangles') and m a marker's local mobility "
        "(doc/numerics.md, 'Semi-implicit membrane force'): the stiff modes "
        "are damped like backward Euler, the slow ones keep the explicit "
        "force; the bonds and the 3D bending stay explicit. With 'time step "
        "= auto' the membrane's limit is then 'simulation "
        "control/semi-implicit membrane stability constant'.",
        this->prm,
        Patterns::Selection("explicit|semi-implicit"));
      add_parameter("semi-implicit mobility constant",
                    mobility_constant,
                    "c_m in the marker mobility of 'membrane force = "
                    "semi-implicit': 2D m = l_ref / (c_m mu h), 3D m = 1 / "
                    "(c_m mu h) (l_ref: mean reference segment length, mu: "
                    "mean viscosity of the fluids on both sides, h: finest "
                    "cell). Smaller values damp more strongly; the force "
                    "stays stable while m is at least half the fluid's true "
                    "mobility of the stiffest mode.",
                    this->prm,
                    Patterns::Double(0.01, 1000));
      add_parameter(
        "semi-implicit bonds",
        semi_implicit_bonds,
        "Needs 'membrane force = semi-implicit': each bonded cluster's "
        "stiffness enters K too, as a spring on the markers that carry its "
        "force (with the membrane's mobility), and 'time step = auto' takes "
        "'simulation control/semi-implicit bond step factor' times the "
        "explicit bonds' bound (0: none). Stable at larger steps, but the mobility of a "
        "bond beside the no-slip wall is smaller than the membrane's, and "
        "the clusters then lag behind their load: in 2D t_c moves by 5-9% "
        "at 6-8 us in the default scene (doc/benchmarks/time_step.md; 3D: "
        "doc/detachment_3d.md). Off: the bonds stay explicit and 'time step "
        "= auto' keeps to 'simulation control/bond stability constant'.",
        this->prm);
      parse_parameters_call_back.connect([this]() {
        membrane_force = membrane_force_name == "semi-implicit" ?
                           semi_implicit_force :
                           explicit_force;
        AssertThrow(!semi_implicit_bonds
                      || membrane_force == semi_implicit_force,
                    ExcMessage("front coupling/semi-implicit bonds = true "
                               "needs front coupling/membrane force = "
                               "semi-implicit (the bonds' springs enter the "
                               "membrane's linearized force); with 'explicit' "
                               "it must be false."));
      });
    }
  } // namespace coupling
} // namespace cellfront
