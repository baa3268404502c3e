#!/usr/bin/env python3
"""Derive the closed-form compliance of a circular-arc cantilever (docs/model.md, eq. M4).

Castigliano / unit-load method: for a wrench (F; M) applied at the free end P, the section
resultants at the section an angle phi from P are linear in the wrench, s(phi) = B(phi) w, and
the compliance is C = int_0^alpha B^T H B R dphi with H the diagonal of section flexibilities.
Frame (the paper's tip frame): origin P, e1 tangent at P pointing into the link (toward the clamp),
e2 outward radial at P, e3 = e1 x e2. Ordering here is ours: translation first (F1 F2 F3 M1 M2 M3).

Run with Debian's python3-sympy:  /usr/bin/python3 tools/derive_curved_beam.py
It prints every non-zero entry of C; src/elements/curved_beam.cpp implements them.
"""
import sympy as sp

phi, alpha, R = sp.symbols("phi alpha R", positive=True)
EA, GAs, GJ, EIr, EIn = sp.symbols("EA GA_s GJ EI_radial EI_normal", positive=True)

e1, e2, e3 = sp.Matrix([1, 0, 0]), sp.Matrix([0, 1, 0]), sp.Matrix([0, 0, 1])
r = R * sp.sin(phi) * e1 + R * (sp.cos(phi) - 1) * e2          # section centroid from P
t = sp.cos(phi) * e1 - sp.sin(phi) * e2                          # tangent (axial direction)
n = sp.sin(phi) * e1 + sp.cos(phi) * e2                          # outward radial
F = sp.Matrix(sp.symbols("F1 F2 F3"))
M = sp.Matrix(sp.symbols("M1 M2 M3"))
force = F
moment = M - r.cross(F)                                          # moment about the centroid
resultants = sp.Matrix([force.dot(t), force.dot(n), force.dot(e3),
                        moment.dot(t), moment.dot(n), moment.dot(e3)])
w = sp.Matrix(list(F) + list(M))
B = resultants.jacobian(w)
H = sp.diag(1 / EA, 1 / GAs, 1 / GAs, 1 / GJ, 1 / EIr, 1 / EIn)
integrand = (B.T * H * B * R).applyfunc(sp.expand)
C = integrand.applyfunc(lambda e: sp.simplify(sp.integrate(e, (phi, 0, alpha))))
names = ["u1", "u2", "u3", "th1", "th2", "th3"]
for i in range(6):
    for j in range(i, 6):
        if C[i, j] != 0:
            coeffs = sp.collect(sp.expand(C[i, j]), [1 / EA, 1 / GAs, 1 / GJ, 1 / EIr, 1 / EIn],
                                evaluate=False)
            terms = ", ".join(f"{k}: {sp.simplify(v)}" for k, v in coeffs.items())
            print(f"C[{names[i]},{names[j]}] = {terms}")
