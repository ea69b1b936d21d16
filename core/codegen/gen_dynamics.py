#!/usr/bin/env python3
"""Generate the closed-form ULEL dynamics (core/src/model/generated_dynamics.cpp).

Input: model_card_expressions.txt, the closed form M(q), C(q, dq), G(q) of the
model card (../shared/reference/model-card.md, derived from thesis ch. 2 by a
symbolic Lagrange derivation, modified DH of Khalil).

Output: straight-line C++ (common subexpressions eliminated by SymPy) for
  * M(q), C(q, dq)*v + G(q) and the pieces separately, given chi;
  * the base regressor W(q, dq, ddq) in R^{3x19}, from tau = M ddq + C dq + G + D;
  * the Slotine-Li regressor W_r(q, dq, dqr, ddqr), from M ddqr + C(q,dq) dqr + G + D(dq).
Trigonometry of sums and multiples (sin(q1 + q2), cos(2*q3), ...) is expanded
by the angle-sum identities, so each function calls sin/cos of q1, q2, q3 only
(fused by GCC into at most three sincos calls): about 1.7x faster than one call
per distinct angle, with differences at the 1e-16 level.
W and W_r are generated from their own definitions (not one from the other)
so that the test W_r(q, dq, dq, ddq) == W(q, dq, ddq) checks something.

Usage (regenerate after changing the expressions; the output is committed):
  python3 core/codegen/gen_dynamics.py > core/src/model/generated_dynamics.cpp
Needs SymPy (Debian: python3-sympy).
"""
import pathlib
import re
import sys

import sympy as sp

HERE = pathlib.Path(__file__).resolve().parent
CHI_NAMES = ["ZZ1R", "MX1R", "MY1", "ZZ2R", "MX2R", "MY2R", "XX3R", "XY3", "XZ3",
             "YZ3", "ZZ3", "MX3", "MY3", "Fc1", "Fc2", "Fc3", "Fv1", "Fv2", "Fv3"]

q = sp.symbols("q1 q2 q3", real=True)
dq = sp.symbols("dq1 dq2 dq3", real=True)
ddq = sp.symbols("ddq1 ddq2 ddq3", real=True)
dqr = sp.symbols("dqr1 dqr2 dqr3", real=True)
ddqr = sp.symbols("ddqr1 ddqr2 ddqr3", real=True)
sgn = sp.symbols("sgn1 sgn2 sgn3", real=True)  # sign(dq_i), computed outside
v = sp.symbols("v1 v2 v3", real=True)
l1, l2, r3, g = sp.symbols("l1 l2 r3 g", real=True)
chi = sp.symbols(" ".join(CHI_NAMES), real=True)
syms = {s.name: s for s in (*q, *dq, l1, l2, r3, g, *chi)}


def read_expressions(symbols):
    """The model card's expressions by name ("M11", "G2", ...), over `symbols` (name -> SymPy symbol)."""
    exprs = {}
    for line in (HERE / "model_card_expressions.txt").read_text().splitlines():
        if "=" not in line:
            continue
        name, rhs = (p.strip() for p in line.split("=", 1))
        exprs[name] = sp.sympify(rhs, locals=symbols)
    return exprs


def load():
    exprs = read_expressions(syms)
    M = sp.Matrix(3, 3, lambda i, j: exprs[f"M{i + 1}{j + 1}"])
    C = sp.Matrix(3, 3, lambda i, j: exprs[f"C{i + 1}{j + 1}"])
    G = sp.Matrix(3, 1, lambda i, _: exprs[f"G{i + 1}"])
    return M, C, G


def friction():
    Fc = chi[13:16]
    Fv = chi[16:19]
    return sp.Matrix([Fc[i] * sgn[i] + Fv[i] * dq[i] for i in range(3)])


# Trigonometry of the joint angles only: every sin/cos of a sum or multiple
# (sin(q1 + q2), cos(2*q3), ...) is expanded by the angle-sum identities into
# products of sq_i = sin(q_i), cq_i = cos(q_i), so each function evaluates at
# most three sin/cos pairs (which the compiler fuses into sincos calls).
SQ = sp.symbols("sq1 sq2 sq3", real=True)
CQ = sp.symbols("cq1 cq2 cq3", real=True)


def to_joint_sincos(e):
    e = sp.expand_trig(e)
    e = e.subs({sp.sin(q[i]): SQ[i] for i in range(3)}).subs({sp.cos(q[i]): CQ[i] for i in range(3)})
    assert not e.has(sp.sin) and not e.has(sp.cos), e
    return e


def sincos_unpack(body):
    """sin/cos of the joint angles the body uses."""
    lines = []
    for i in range(3):
        for sym, fn in ((SQ[i], "sin"), (CQ[i], "cos")):
            if re.search(rf"\b{sym.name}\b", body):
                lines.append(f"  const double {sym.name} = {fn}(q{i + 1});")
    return "\n".join(lines)


def ccode(e):
    """C code with squares as products (pow(x, 2) -> (x*x))."""
    return re.sub(r"pow\((\w+), 2\)", r"(\1*\1)", sp.ccode(e))


def emit(name, signature, outputs, comment):
    """outputs: list of (c_lvalue, sympy_expr)."""
    exprs = [to_joint_sincos(e) for _, e in outputs]
    repl, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("x"), optimizations="basic")
    lines = [f"// {comment}", f"void {name}({signature}) noexcept {{"]
    for s, e in repl:
        lines.append(f"  const double {s} = {ccode(e)};")
    for (lhs, _), e in zip(outputs, reduced):
        lines.append(f"  {lhs} = {ccode(e)};")
    lines.append("}")
    return "\n".join(lines)


def chi_unpack(body):
    """Unpack only the parameters the body uses (no unused variables)."""
    return "\n".join(f"  const double {n} = chi[{i}];" for i, n in enumerate(CHI_NAMES)
                     if re.search(rf"\b{n}\b", body))


def main():
    M, C, G = load()
    D = friction()
    qdd = sp.Matrix(ddq)
    tau = M * qdd + C * sp.Matrix(dq) + G + D
    tau_r = M * sp.Matrix(ddqr) + C * sp.Matrix(dqr) + G + D
    W = tau.jacobian(chi)
    Wr = tau_r.jacobian(chi)
    # Sanity: tau is linear in chi.
    assert all(sp.simplify(sp.diff(W[i, j], chi[k])) == 0 for i in range(3) for j in range(19) for k in (0, 11))

    pre = ("const double q1 = q[0], q2 = q[1], q3 = q[2];\n"
           "  const double dq1 = dq[0], dq2 = dq[1], dq3 = dq[2];\n")
    geo = "  const double l1 = geo.l1_m, l2 = geo.l2_m, r3 = geo.r3_m, g = geo.gravity_mps2;\n"
    sgn_line = "  const double sgn1 = signum(dq1), sgn2 = signum(dq2), sgn3 = signum(dq3);\n"

    out = []
    out.append("// GENERATED by core/codegen/gen_dynamics.py from model_card_expressions.txt. Do not edit.\n"
               "// clang-format off\n"
               "#include \"model/generated_dynamics.hpp\"\n\n"
               "#include <cmath>\n\n"
               "namespace ulel::model::generated {\n"
               "namespace {\n"
               "inline double signum(double x) noexcept { return static_cast<double>((x > 0.0) - (x < 0.0)); }\n"
               "}  // namespace\n")
    using = "using std::cos; using std::sin;\n"

    def body_fn(name, sig, outputs, comment, need_dq, need_sgn, need_chi):
        txt = emit(name, sig, outputs, comment)
        head, rest = txt.split("{\n", 1)
        prefix = "  " + using
        prefix += "  const double q1 = q[0], q2 = q[1], q3 = q[2];\n"
        if need_dq:
            prefix += "  const double dq1 = dq[0], dq2 = dq[1], dq3 = dq[2];\n"
        prefix += geo
        if need_sgn:
            prefix += sgn_line
        if need_chi:
            prefix += chi_unpack(rest) + "\n"
        prefix += sincos_unpack(rest) + "\n"
        prefix = prefix.replace("  const double ", "  [[maybe_unused]] const double ")
        return head + "{\n" + prefix + rest

    # Mass matrix and bias h = C(q,dq) dq + G(q) together (forward dynamics, plant).
    h = C * sp.Matrix(dq) + G
    outs = [(f"M({i}, {j})", M[i, j]) for i in range(3) for j in range(i, 3)]
    outs += [(f"h({i})", h[i]) for i in range(3)]
    txt = body_fn("massAndBias",
                  "const Geometry& geo, const Chi& chi, const Vec3& q, const Vec3& dq, Mat3& M, Vec3& h",
                  outs, "M(q) (upper triangle, mirrored below) and h = C(q,dq)dq + G(q). No friction.",
                  True, False, True)
    txt = txt.replace("\n}", "\n  M(1, 0) = M(0, 1); M(2, 0) = M(0, 2); M(2, 1) = M(1, 2);\n}")
    out.append(txt)

    outs = [(f"M({i}, {j})", M[i, j]) for i in range(3) for j in range(i, 3)]
    txt = body_fn("massMatrix", "const Geometry& geo, const Chi& chi, const Vec3& q, Mat3& M",
                  outs, "M(q), from the model card.", False, False, True)
    txt = txt.replace("\n}", "\n  M(1, 0) = M(0, 1); M(2, 0) = M(0, 2); M(2, 1) = M(1, 2);\n}")
    out.append(txt)

    outs = [(f"C({i}, {j})", C[i, j]) for i in range(3) for j in range(3)]
    out.append(body_fn("coriolisMatrix", "const Geometry& geo, const Chi& chi, const Vec3& q, const Vec3& dq, Mat3& C",
                       outs, "C(q, dq) from Christoffel symbols (model card).", True, False, True))

    outs = [(f"G({i})", G[i]) for i in range(3)]
    out.append(body_fn("gravityVector", "const Geometry& geo, const Chi& chi, const Vec3& q, Vec3& G",
                       outs, "G(q) (model card).", False, False, True))

    outs = [(f"W({i}, {j})", W[i, j]) for i in range(3) for j in range(19) if W[i, j] != 0]
    txt = body_fn("regressor", "const Geometry& geo, const Vec3& q, const Vec3& dq, const Vec3& ddq, Regressor& W",
                  outs, "Base regressor W(q,dq,ddq): tau = W chi (eq. 3.1). Zero entries are set by the caller.",
                  True, True, False)
    txt = txt.replace("const double q1 = q[0], q2 = q[1], q3 = q[2];\n",
                      "const double q1 = q[0], q2 = q[1], q3 = q[2];\n"
                      "  [[maybe_unused]] const double ddq1 = ddq[0], ddq2 = ddq[1], ddq3 = ddq[2];\n", 1)
    out.append(txt)

    outs = [(f"W({i}, {j})", Wr[i, j]) for i in range(3) for j in range(19) if Wr[i, j] != 0]
    txt = body_fn("slotineLiRegressor",
                  "const Geometry& geo, const Vec3& q, const Vec3& dq, const Vec3& dqr, const Vec3& ddqr, Regressor& W",
                  outs, "Slotine-Li regressor W_r(q,dq,dqr,ddqr) (eq. 3.10). Zero entries are set by the caller.",
                  True, True, False)
    txt = txt.replace("const double q1 = q[0], q2 = q[1], q3 = q[2];\n",
                      "const double q1 = q[0], q2 = q[1], q3 = q[2];\n"
                      "  [[maybe_unused]] const double dqr1 = dqr[0], dqr2 = dqr[1], dqr3 = dqr[2];\n"
                      "  [[maybe_unused]] const double ddqr1 = ddqr[0], ddqr2 = ddqr[1], ddqr3 = ddqr[2];\n", 1)
    out.append(txt)

    out.append("}  // namespace ulel::model::generated\n// clang-format on")
    sys.stdout.write("\n\n".join(out) + "\n")


if __name__ == "__main__":
    main()
