#!/usr/bin/python3
"""Body force of a manufactured solution of cellfront's flow equations,

    rho (u_t + (u . grad) u) = div(mu (grad u + grad u^T)) - grad p + f,

printed in deal.II's muparser syntax for a `body force` subsection (Debian's
python3-sympy; run with /usr/bin/python3).

    /usr/bin/python3 tools/mms_forcing.py --u EXPR --v EXPR [--w EXPR] --p EXPR
        [--rho EXPR] [--mu EXPR] [--stokes]

Expressions are in x, y, t (and z with --w, the 3D velocity's third
component; sympy syntax, pi allowed). The script also checks that div u = 0.
"""
import argparse

import sympy as sp
from sympy.printing.str import StrPrinter


class MuparserPrinter(StrPrinter):
    """muparser has no pow(): integer powers become products."""

    def _print_Pow(self, expr):
        base, exp = expr.as_base_exp()
        b = "(" + self._print(base) + ")"
        if exp.is_Integer and exp > 0:
            return "(" + "*".join([b] * int(exp)) + ")"
        if exp.is_Integer and exp < 0:
            return "(1/(" + "*".join([b] * int(-exp)) + "))"
        if exp == sp.Rational(1, 2):
            return "sqrt" + b
        return "(" + b + "^(" + self._print(exp) + "))"


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--u", required=True)
    parser.add_argument("--v", required=True)
    parser.add_argument("--w", default=None, help="third component (3D)")
    parser.add_argument("--p", required=True)
    parser.add_argument("--rho", default="1")
    parser.add_argument("--mu", default="1")
    parser.add_argument("--stokes", action="store_true",
                        help="no convective term")
    a = parser.parse_args()

    x, y, z, t = sp.symbols("x y z t")
    env = {"x": x, "y": y, "z": z, "t": t, "pi": sp.pi}
    components = [a.u, a.v] + ([a.w] if a.w is not None else [])
    dim = len(components)
    X = [x, y, z][:dim]
    u = sp.Matrix([sp.sympify(c, env) for c in components])
    p, rho, mu = (sp.sympify(s, env) for s in (a.p, a.rho, a.mu))

    div = sp.simplify(sum(sp.diff(u[i], X[i]) for i in range(dim)))
    if div != 0:
        raise SystemExit(f"div u = {div} is not zero")

    grad = sp.Matrix(dim, dim, lambda i, j: sp.diff(u[i], X[j]))
    stress = mu * (grad + grad.T)
    f = []
    for i in range(dim):
        inertia = sp.diff(u[i], t)
        if not a.stokes:
            inertia += sum(u[j] * grad[i, j] for j in range(dim))
        viscous = sum(sp.diff(stress[i, j], X[j]) for j in range(dim))
        f.append(sp.simplify(rho * inertia - viscous + sp.diff(p, X[i])))

    printer = MuparserPrinter()
    print("    set Function expression = " + "; ".join(printer.doprint(c) for c in f))


if __name__ == "__main__":
    main()
