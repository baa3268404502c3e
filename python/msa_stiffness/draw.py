"""Drawings: the manipulator at a pose with its compliance ellipsoids, and design comparisons.

python3 -m msa_stiffness.draw DESIGN Z,Y,X MODE OUT.png   (called by `msa-stiffness draw`)
"""
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import msa_stiffness as msa  # noqa: E402

COLOURS = ["tab:blue", "tab:orange", "tab:green", "tab:red", "tab:purple", "tab:brown"]


def _arc(a, b, radius, steps=40):
    """Points of the great-circle arc of `radius` from direction a to direction b."""
    a, b = np.asarray(a, float), np.asarray(b, float)
    angle = np.arccos(np.clip(a @ b, -1, 1))
    t = np.linspace(0, 1, steps)[:, None]
    return radius * (np.sin((1 - t) * angle) * a + np.sin(t * angle) * b) / np.sin(angle)


def _ellipsoid(axes, centre, scale, colour, panel):
    """Surface of the ellipsoid {C^(1/2) x : |x| = 1} scaled, C the compliance block."""
    values, vectors = np.linalg.eigh(axes)
    radii = scale * np.sqrt(values / values.max())
    u, v = np.mgrid[0:2 * np.pi:30j, 0:np.pi:15j]
    sphere = np.stack([np.cos(u) * np.sin(v), np.sin(u) * np.sin(v), np.cos(v)], axis=-1)
    points = (sphere * radii) @ vectors.T + centre
    panel.plot_surface(points[..., 0], points[..., 1], points[..., 2], color=colour, alpha=0.25,
                       linewidth=0)


def draw(design, orientation, out, mode=""):
    """The legs as arcs on their spheres (proximal radius R1, distal R2), joint axes as lines
    through O, the platform triangle, and the translational (blue) and rotational (red)
    compliance ellipsoids at O (axes proportional to the square roots of the compliance
    eigenvalues, largest = R1 / 3)."""
    legs = msa.leg_geometry(design, orientation, mode)
    r1, r2 = design.radii
    K = msa.stiffness(design, orientation, mode)
    C = np.linalg.inv(K)
    figure = plt.figure(figsize=(7.5, 7))
    panel = figure.add_subplot(projection="3d")
    for i, leg in enumerate(legs):
        colour = COLOURS[i % len(COLOURS)]
        u, w, v = (np.array(leg[k]) for k in ("u", "w", "v"))
        p = _arc(u, w, r1)
        d = _arc(w, v, r2)
        panel.plot(*p.T, color=colour, lw=3, label=f"leg {i + 1} ({leg['actuation']} actuated)")
        panel.plot(*d.T, color=colour, lw=3, ls="-")
        if r1 != r2:
            panel.plot(*np.array([r1 * w, r2 * w]).T, color=colour, lw=3)
        for axis, radius, style in ((u, r1, "--"), (w, max(r1, r2), ":"), (v, r2, ":")):
            panel.plot(*np.array([np.zeros(3), 1.15 * radius * axis]).T, color=colour, lw=0.8,
                       ls=style)
        panel.scatter(*(r1 * u), color="k", s=30, marker="s")  # motor / base joint
    platform = np.array([r2 * np.array(leg["v"]) for leg in legs] + [r2 * np.array(legs[0]["v"])])
    panel.plot(*platform.T, color="k", lw=1.5, label="platform")
    _ellipsoid(C[:3, :3], np.zeros(3), r1 / 3, "tab:blue", panel)
    _ellipsoid(C[3:, 3:], np.zeros(3), r1 / 4, "tab:red", panel)
    panel.set_xlabel("x_B (m)")
    panel.set_ylabel("y_B (m)")
    panel.set_zlabel("z_B (m)")
    limit = 1.2 * max(r1, r2)
    panel.set_xlim(-limit, limit)
    panel.set_ylim(-limit, limit)
    panel.set_zlim(-limit, limit)
    panel.set_box_aspect((1, 1, 1))
    worst_force = np.linalg.eigvalsh(C[:3, :3]).max()
    worst_moment = np.linalg.eigvalsh(C[3:, 3:]).max()
    panel.set_title(f"{design.name} at Z,Y,X = {tuple(orientation)} deg\n"
                    f"compliance ellipsoids at O: translational (blue, worst "
                    f"{worst_force * 1e6:.3g} um/N), rotational (red, worst "
                    f"{np.degrees(worst_moment):.3g} deg/(N m))", fontsize=9)
    panel.legend(loc="upper left", fontsize=8)
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    plt.close(figure)


def compare(designs, labels, grid, index, out, at=(0.0, 0.0, 0.0)):
    """One index of several designs over the same grid, side by side with one colour scale."""
    from .plot import UNITS, heat_map
    maps = [msa.map(d, grid, at=at, index=(index,)) for d in designs]
    finite = np.concatenate([m[index][np.isfinite(m[index])] for m in maps])
    low, high = finite.min(), finite.max()
    axes = maps[0]["axes"]
    figure, panels = plt.subplots(1, len(maps), figsize=(5.2 * len(maps), 4.4), squeeze=False)
    label, unit = UNITS[index]
    for panel, m, name in zip(panels[0], maps, labels):
        if len(axes) == 1:
            panel.plot(axes[0][1], m[index])
            panel.set_ylim(low, high)
            panel.set_xlabel(axes[0][0].upper() + " (deg)")
            panel.set_ylabel(f"{label} ({unit})")
        else:
            heat_map(figure, panel, axes, m[index], label, unit, vmin=low, vmax=high)
        panel.set_title(name, fontsize=10)
    figure.suptitle(f"{label} over {grid} (grey: unreachable or singular; +: home)", fontsize=10)
    figure.tight_layout()
    figure.savefig(out, dpi=110)
    plt.close(figure)


def main(argv):
    if len(argv) != 5:
        print("usage: python3 -m msa_stiffness.draw DESIGN Z,Y,X MODE OUT.png", file=sys.stderr)
        return 2
    design = msa.Design.from_yaml(argv[1])
    orientation = tuple(float(x) for x in argv[2].split(","))
    draw(design, orientation, argv[4], "" if argv[3] == "default" else argv[3])
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
