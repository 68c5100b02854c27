"""Draw docs/conventions.png: the TDR-SLIP leg and the sign conventions used throughout the project.

Run: .venv/bin/python docs/conventions_figure.py [--out docs/conventions.png]

Geometry is eq. (1) of the paper with the default dimensionless leg (l0 = 1): the rim (a half circle of
radius r) rolls on the ground; its centre is at (r(phi - phi0 - theta + theta0), r); the joint lies on the
rim circle at centre + r(-cos(phi - theta), sin(phi - theta)); the upper segment of length l runs from the
joint to the point mass at angle theta above the horizontal. The stance poses in panel (b) are kinematics
only (spring held at rest, phi = phi0); they show the direction of the motion, not a solved stance.
"""

from __future__ import annotations

import argparse
import math
from pathlib import Path

import matplotlib

matplotlib.use('Agg')

import matplotlib.pyplot as plt
from matplotlib.axes import Axes
from matplotlib.patches import Arc, FancyArrowPatch

# Table I: r = 70 mm, l0 = 146 mm (standing hip height), phi0 = 60 deg => l = l0 - r (1 - cos phi0).
R_MM, L0_MM, PHI0_DEG = 70.0, 146.0, 60.0
R = R_MM / L0_MM
L = 1.0 - R * (1.0 - math.cos(math.radians(PHI0_DEG)))
PHI0 = math.radians(PHI0_DEG)

BETA = math.radians(75.0)
ALPHA = math.radians(20.0)

Point = tuple[float, float]


def leg_points(theta: float, phi: float, theta0: float = BETA) -> tuple[Point, Point, Point, Point]:
    """Rim centre, joint, mass and ground contact point of the stance leg, eq. (1)."""
    cx = R * (phi - PHI0 - theta + theta0)
    centre = (cx, R)
    joint = (cx - R * math.cos(phi - theta), R + R * math.sin(phi - theta))
    mass = (joint[0] + L * math.cos(theta), joint[1] + L * math.sin(theta))
    return centre, joint, mass, (cx, 0.0)


def draw_leg(ax: Axes, theta: float, phi: float, *, color: str, alpha: float = 1.0, lw: float = 2.5) -> None:
    centre, joint, mass, contact = leg_points(theta, phi)
    # The rim: the half circle that starts at the joint and runs through the contact point.
    start = math.degrees(math.pi + theta - phi)
    ax.add_patch(Arc(centre, 2 * R, 2 * R, theta1=start, theta2=start + 180.0, color=color, lw=lw,
                     alpha=alpha, zorder=3))
    ax.plot([joint[0], mass[0]], [joint[1], mass[1]], color=color, lw=lw, alpha=alpha, zorder=3,
            solid_capstyle='round')
    ax.plot(*joint, 'o', ms=7, mfc='white', mec=color, mew=2, alpha=alpha, zorder=5)
    ax.plot(*mass, 'o', ms=16, color=color, alpha=alpha, zorder=6)
    ax.plot(*contact, '^', ms=7, color=color, alpha=alpha, zorder=4)


def draw_ground(ax: Axes, x0: float, x1: float) -> None:
    ax.plot([x0, x1], [0.0, 0.0], color='black', lw=1.5, zorder=2)
    n = int((x1 - x0) / 0.06)
    for i in range(n + 1):
        x = x0 + i * 0.06
        ax.plot([x, x - 0.04], [0.0, -0.05], color='0.45', lw=0.8, zorder=1)


def angle_arc(ax: Axes, at: Point, radius: float, a0: float, a1: float, color: str, *, arrow: bool = False,
              lw: float = 1.4) -> None:
    """Arc from angle a0 to a1 (radians, counter-clockwise positive) at `at`; arrow-headed at a1 if asked."""
    lo, hi = sorted((math.degrees(a0), math.degrees(a1)))
    ax.add_patch(Arc(at, 2 * radius, 2 * radius, theta1=lo, theta2=hi, color=color, lw=lw, zorder=7))
    if arrow:
        tip = (at[0] + radius * math.cos(a1), at[1] + radius * math.sin(a1))
        step = -0.08 if a1 > a0 else 0.08
        tail = (at[0] + radius * math.cos(a1 + step), at[1] + radius * math.sin(a1 + step))
        ax.add_patch(FancyArrowPatch(tail, tip, arrowstyle='-|>', mutation_scale=13, color=color, lw=lw,
                                     zorder=7))


def arrow(ax: Axes, tail: Point, tip: Point, color: str, *, lw: float = 1.8, scale: float = 16) -> None:
    ax.add_patch(FancyArrowPatch(tail, tip, arrowstyle='-|>', mutation_scale=scale, color=color, lw=lw,
                                 zorder=8, shrinkA=0, shrinkB=0))


def panel_touchdown(ax: Axes) -> None:
    theta, phi = BETA, PHI0
    centre, joint, mass, contact = leg_points(theta, phi)
    draw_ground(ax, -1.05, 0.95)
    draw_leg(ax, theta, phi, color='tab:blue')

    # Axes: origin at the touchdown contact point, x forward (direction of running), y up.
    arrow(ax, (0.0, 0.0), (0.72, 0.0), 'black', lw=1.4, scale=14)
    arrow(ax, (0.0, 0.0), (0.0, 0.24), 'black', lw=1.4, scale=14)
    ax.text(0.74, 0.025, 'x (forward)', fontsize=10, va='bottom')
    ax.text(0.03, 0.24, 'y', fontsize=10, va='top')
    ax.text(0.05, -0.13, 'O: contact point at touchdown, x = 0 (θ0 = β)', fontsize=9)

    # Rim centre and the two radii.
    ax.plot(*centre, '+', ms=10, mew=2, color='tab:blue', zorder=6)
    ax.plot([joint[0], centre[0]], [joint[1], centre[1]], ls='--', color='tab:blue', lw=1.0, zorder=2)
    ax.plot([centre[0], contact[0]], [centre[1], contact[1]], ls=':', color='tab:blue', lw=1.0, zorder=2)
    ax.text(centre[0] + 0.03, centre[1] + 0.03, 'rim centre\n(r(φ−φ0−θ+θ0), r)', fontsize=9, va='bottom')
    ax.text(0.02, 0.33, 'r', fontsize=11, color='tab:blue', style='italic')
    ax.text(0.56, 0.22, 'rim: half circle,\nradius r, rolls\nwithout slip', fontsize=9, color='tab:blue')

    # Upper segment, joint, mass.
    mid = ((joint[0] + mass[0]) / 2, (joint[1] + mass[1]) / 2)
    ax.text(mid[0] - 0.1, mid[1] + 0.03, 'l', fontsize=12, color='tab:blue', style='italic')
    ax.text(joint[0] - 0.06, joint[1] + 0.03, 'joint:\nspring k_t\n+ damper c_t', fontsize=9, ha='right',
            va='bottom')
    ax.text(mass[0] - 0.17, mass[1] - 0.02, 'm', fontsize=12, ha='right', va='center', style='italic')

    # theta: from the horizontal through the joint up to the upper segment (= beta at touchdown).
    ax.plot([joint[0], joint[0] + 0.34], [joint[1], joint[1]], ls=':', color='0.3', lw=1.0)
    angle_arc(ax, joint, 0.30, 0.0, theta, 'tab:red', arrow=True)
    ax.text(joint[0] + 0.38 * math.cos(0.9), joint[1] + 0.38 * math.sin(0.9), 'θ = β', fontsize=12,
            color='tab:red', va='center')
    # phi: between the upper segment and the line joint -> rim centre (= phi0 at touchdown).
    angle_arc(ax, joint, 0.14, theta - phi, theta, 'tab:green', arrow=False)
    ax.text(joint[0] + 0.2 * math.cos(0.75), joint[1] + 0.2 * math.sin(0.75), 'φ', fontsize=11,
            color='tab:green', ha='center', va='center')
    ax.text(-0.67, 0.27,
            'φ = φ0: from the upper\nsegment to the line\njoint → rim centre', fontsize=8.5,
            color='tab:green', ha='center', va='top')

    # Touchdown velocity: speed v, angle alpha BELOW the horizontal.
    tip = (mass[0] + 0.5 * math.cos(-ALPHA), mass[1] + 0.5 * math.sin(-ALPHA))
    arrow(ax, mass, tip, 'tab:purple', lw=2.2, scale=18)
    ax.text(tip[0] + 0.02, tip[1] - 0.02, 'v', fontsize=12, color='tab:purple', style='italic', va='top')
    ax.plot([mass[0], mass[0] + 0.55], [mass[1], mass[1]], ls=':', color='0.3', lw=1.0)
    angle_arc(ax, mass, 0.38, -ALPHA, 0.0, 'tab:purple')
    ax.text(mass[0] + 0.41, mass[1] - 0.075, 'α > 0 (falling)', fontsize=10, color='tab:purple', va='center')

    # Hip torque: drawn in its positive sense, clockwise = -theta, doing positive work on forward running.
    angle_arc(ax, mass, 0.12, math.radians(200.0), math.radians(-10.0), 'tab:orange', arrow=True, lw=2.0)
    ax.text(mass[0] - 0.1, mass[1] + 0.14, 'τ > 0 (clockwise, −θ)', fontsize=11, color='tab:orange',
            ha='right')

    # Touchdown height of the mass.
    xh = -0.92
    ax.annotate('', xy=(xh, mass[1]), xytext=(xh, 0.0),
                arrowprops={'arrowstyle': '<->', 'color': '0.25', 'lw': 1.0})
    ax.plot([xh - 0.03, mass[0] - 0.06], [mass[1], mass[1]], ls=':', color='0.5', lw=0.8)
    ax.text(xh + 0.03, 0.5 * mass[1], 'y_TD', fontsize=10, rotation=90, va='center')

    ax.set_title('(a) touchdown: θ = β, spring at rest (φ = φ0)', fontsize=12)


def panel_stance(ax: Axes) -> None:
    draw_ground(ax, -0.65, 1.05)
    poses = ((BETA, 'touchdown', 'tab:blue', 1.0), (math.radians(51.0), 'mid-stance', 'tab:gray', 0.55),
             (math.radians(28.0), 'liftoff', 'tab:brown', 0.75))
    for theta, name, color, alpha in poses:
        draw_leg(ax, theta, PHI0, color=color, alpha=alpha, lw=2.0)
        _, _, mass, _ = leg_points(theta, PHI0)
        ax.text(mass[0], mass[1] + 0.085, f'{name}\nθ = {math.degrees(theta):.0f}°', fontsize=9,
                ha='center', va='bottom', color=color)
    # Path of the mass (kinematic, rigid leg).
    n = 60
    t0, t1 = BETA, math.radians(28.0)
    path = [leg_points(t0 + (t1 - t0) * i / n, PHI0)[2] for i in range(n + 1)]
    ax.plot([p[0] for p in path], [p[1] for p in path], ls='--', color='0.35', lw=1.0, zorder=2)

    arrow(ax, (-0.35, 1.5), (0.6, 1.5), 'black', lw=1.5)
    ax.text(0.125, 1.53, 'running forward: x increases,\nθ decreases in stance, the rim rolls clockwise',
            fontsize=10, ha='center', va='bottom')
    centre = leg_points(BETA, PHI0)[0]
    angle_arc(ax, centre, 0.12, math.radians(160.0), math.radians(20.0), 'tab:blue', arrow=True, lw=1.6)
    lines = (
        'positive work of the hip torque over a stance:',
        '    W_τ = τ (θ_TD − θ_LO) > 0 for τ > 0',
        'generalized forces, eq. (6) with this sign:',
        '    Q_θ = −τ,  Q_φ = 0',
        'touchdown: the falling mass reaches',
        '    y_TD = r + r sin(φ0 − β) + l sin β',
        'liftoff: vertical ground force m(ÿ + g) = 0',
        'flight: ballistic; leg resets to β, φ = φ0',
    )
    ax.text(-0.62, -0.12, '\n'.join(lines), fontsize=9.5, va='top', family='DejaVu Sans',
            bbox={'boxstyle': 'round', 'fc': '0.97', 'ec': '0.7'})
    ax.set_title('(b) stance (kinematics of eq. (1), spring held at rest)', fontsize=12)


def make_figure(out: Path) -> None:
    fig, (ax_a, ax_b) = plt.subplots(1, 2, figsize=(13.0, 6.6), gridspec_kw={'width_ratios': [1.05, 1.0]})
    panel_touchdown(ax_a)
    panel_stance(ax_b)
    ax_a.set_xlim(-1.08, 1.05)
    ax_a.set_ylim(-0.28, 1.6)
    ax_b.set_xlim(-0.68, 1.08)
    ax_b.set_ylim(-0.85, 1.78)
    for ax in (ax_a, ax_b):
        ax.set_aspect('equal')
        ax.axis('off')
    caption = (
        'Dimensionless (l0 = m = g = 1), l0 = l + r(1 − cos φ0) = standing hip height.  '
        f'Table I: r = {R_MM:.0f} mm, φ0 = {PHI0_DEG:.0f}°, l0 = {L0_MM:.0f} mm  →  l = {L * L0_MM:.0f} mm '
        f'(l = {L:.3f}, r = {R:.3f}).\n'
        f'Drawn to scale with β = {math.degrees(BETA):.0f}°, α = {math.degrees(ALPHA):.0f}°.  '
        'Torques, stiffness and damping are in units of m g l0; time in √(l0/g); speed in √(g l0).'
    )
    fig.text(0.5, 0.012, caption, ha='center', va='bottom', fontsize=9.5)
    fig.tight_layout(rect=(0.0, 0.06, 1.0, 1.0))
    out.parent.mkdir(parents=True, exist_ok=True)
    fig.savefig(out, dpi=100)
    plt.close(fig)


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--out', type=Path, default=Path(__file__).resolve().parent / 'conventions.png')
    args = parser.parse_args()
    make_figure(args.out)
    print(f'wrote {args.out}')


if __name__ == '__main__':
    main()
