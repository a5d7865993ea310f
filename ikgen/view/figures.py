"""The figures (matplotlib, drawn off screen): the robot in 3D, a planar arm's solutions over its
reachable region, convergence traces, a followed path and reachability slices.

Each function returns a ``Figure``; ``save`` writes it as the file name's format (.png, .svg,
.pdf). The data comes from ``scene``, ``iterative``, ``motion`` and ``reachability``: nothing is
computed here beyond where to draw it.
"""

from __future__ import annotations

from collections.abc import Sequence

import matplotlib

matplotlib.use("Agg")  # off screen, before pyplot: no display is needed or opened

import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402

from ..model import Robot  # noqa: E402
from .scene import Pose, branch_label, draw, extent  # noqa: E402

COLOURS = plt.rcParams["axes.prop_cycle"].by_key()["color"]


def save(figure: Figure, target, fmt: str) -> None:
    """Write ``figure`` to ``target`` (a path or a binary file) as ``fmt`` (png, svg, pdf) and close
    it; reproducible: no date or software stamp in the file."""
    metadata = {"Software": None} if fmt == "png" else {"Creator": None}
    if fmt in ("svg", "pdf"):
        metadata["Date"] = None
    with plt.rc_context({"svg.hashsalt": "ikgen"}):
        figure.savefig(target, format=fmt, dpi=110, bbox_inches="tight", metadata=metadata)
    plt.close(figure)


def robot_3d(robot: Robot, solutions: Sequence[Sequence[float]], target=None, title: str = "") -> Figure:
    """The robot in each configuration (one colour each, labelled with its branch), its joint axes
    as arrows with their numbers, the tool frames and the target frame(s)."""
    poses = [draw(robot, q) for q in solutions]
    figure = plt.figure(figsize=(6.4, 6.0))
    ax = figure.add_subplot(projection="3d")
    targets = [] if target is None else list(np.asarray(target, float).reshape(-1, 4, 4))
    scale = max([extent(poses)] + [float(np.linalg.norm(T[:3, 3])) * 1.1 for T in targets])
    for k, drawn in enumerate(poses):
        colour = COLOURS[k % len(COLOURS)]
        label = branch_label(robot, drawn.q) if len(poses) > 1 else ""
        _stick(ax, drawn, colour, f"{k + 1}" + (f" · {label}" if label else ""), scale, number=k == 0)
    for T in targets:
        _triad(ax, T, 0.18 * scale, ["k", "k", "k"], linewidth=2.5)
    ax.set_box_aspect((1, 1, 1))
    for setter in (ax.set_xlim, ax.set_ylim):
        setter(-scale, scale)
    ax.set_zlim(min(0.0, -0.2 * scale), 1.8 * scale if min(_heights(poses), default=0.0) >= 0 else scale)
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    ax.set_zlabel("z (m)")
    ax.set_title(title or robot.name)
    if any(ax.get_legend_handles_labels()[1]):
        ax.legend(loc="upper left", fontsize=7, bbox_to_anchor=(-0.05, 1.0))
    return figure


def _heights(poses: Sequence[Pose]) -> list[float]:
    return [float(x[2]) for p in poses for link in p.links for x in (link.start, link.end)]


def _stick(ax, drawn: Pose, colour: str, label: str, scale: float, number: bool) -> None:
    for i, link in enumerate(drawn.links):
        xs = np.array([link.start, link.end]).T
        ax.plot(*xs, color=colour, linewidth=3, label=label if i == 0 and label else None)
    for i, joint in enumerate(drawn.joints):
        ax.scatter(*joint.point, color="0.25", s=18, depthshade=False)
        ax.quiver(
            *joint.point, *(joint.axis * 0.15 * scale), color=colour, linewidth=1, arrow_length_ratio=0.3
        )
        if number:
            ax.text(*(joint.point + joint.axis * 0.17 * scale), str(i + 1), fontsize=8)
    _triad(ax, drawn.tool, 0.12 * scale, ["tab:red", "tab:green", "tab:blue"], linewidth=1.2)


def _triad(ax, T: np.ndarray, length: float, colours: list[str], linewidth: float) -> None:
    for k in range(3):
        ax.quiver(
            *T[:3, 3], *(T[:3, k] * length), color=colours[k], linewidth=linewidth, arrow_length_ratio=0.2
        )


def planar_solutions(robot: Robot, region, solutions: Sequence[Sequence[float]], target) -> Figure:
    """A planar arm over its reachable region: the number of solutions at every point of the plane
    (the target's orientation held), the target, and the arm in each of its solutions."""
    figure, ax = plt.subplots(figsize=(6.4, 5.6))
    cmap = plt.get_cmap("Blues", int(region.counts.max()) + 1)
    extent_uv = [region.u[0], region.u[-1], region.v[0], region.v[-1]]
    image = ax.imshow(region.counts.T, origin="lower", extent=extent_uv, cmap=cmap, vmin=-0.5)
    image.set_clim(-0.5, region.counts.max() + 0.5)
    bar = figure.colorbar(image, ax=ax, ticks=range(int(region.counts.max()) + 1))
    bar.set_label("solutions at the point")
    for k, q in enumerate(solutions):
        drawn = draw(robot, q)
        pts = [region.project(link.start) for link in drawn.links] + [region.project(drawn.links[-1].end)]
        label = branch_label(robot, q)
        ax.plot(
            *np.array(pts).T,
            "-o",
            color=COLOURS[(k + 1) % len(COLOURS)],
            linewidth=2.5,
            markersize=4,
            label=f"{k + 1}" + (f" · {label}" if label else ""),
        )
    t = region.project(np.asarray(target, float).reshape(-1, 4, 4)[0][:3, 3])
    ax.plot(*t, "x", color="black", markersize=10, markeredgewidth=2, label="target")
    ax.set_aspect("equal")
    ax.set_xlabel("u (m)")
    ax.set_ylabel("v (m)")
    ax.set_title(f"{robot.name}: {len(solutions)} solution(s) at the target")
    ax.legend(loc="upper right", fontsize=8)
    return figure


def convergence(traces: Sequence, title: str) -> Figure:
    """Position and rotation error against iteration, one line a method (log scale)."""
    figure, ax = plt.subplots(figsize=(6.4, 4.2))
    floor = 1e-17  # an exact zero on a log axis
    for k, trace in enumerate(traces):
        colour = COLOURS[k % len(COLOURS)]
        it = np.arange(len(trace.position))
        for values, style, what in (
            (trace.position, "-o", "position (m)"),
            (trace.rotation, "--s", "rotation (rad)"),
        ):
            ax.semilogy(
                it,
                np.maximum(values, floor),
                style,
                color=colour,
                markersize=3,
                label=f"{trace.method}: {what}",
            )
    ax.set_xlabel("iteration")
    ax.set_ylabel("error")
    ax.set_title(title)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    return figure


def path_trace(robot: Robot, q: np.ndarray, events: Sequence, title: str) -> Figure:
    """Every joint's value along the output rows, its limits dotted where they come near, and the
    events (where the branch did not go on) marked where they stopped the path."""
    figure, ax = plt.subplots(figsize=(7.2, 4.2))
    q = np.asarray(q, float).reshape(len(q), robot.dof)
    rows = np.arange(len(q))
    for j, name in enumerate(robot.joint_names):
        if not len(q):
            break
        colour = COLOURS[j % len(COLOURS)]
        ax.plot(rows, q[:, j], color=colour, label=name)
        near = (q[:, j].min() - 0.5, q[:, j].max() + 0.5)  # a limit far from the path would flatten it
        for bound in robot.joints[j].limits or ():
            if near[0] <= bound <= near[1]:
                ax.axhline(bound, color=colour, linestyle=":", linewidth=0.8)
    stop = max(len(q) - 1, 0)
    for event in events:
        ax.axvline(stop, color="black", linestyle="--")
        ax.annotate(
            f"{event.kind} (pose {event.waypoint})",
            (stop, ax.get_ylim()[1]),
            fontsize=8,
            ha="right",
            va="top",
            rotation=90,
        )
    ax.set_xlabel("row")
    ax.set_ylabel("joint value (rad or m)")
    ax.set_title(title)
    if len(q):
        ax.legend(fontsize=7, ncol=2, loc="best")
    return figure


def reach_slices(robot: Robot, slices: Sequence, title: str) -> Figure:
    """Each slice's reachability: the fraction of the sampled orientations (or, for a task without
    one, whether the point) solved inside the limits, per cell."""
    figure, axes = plt.subplots(1, len(slices), figsize=(4.6 * len(slices), 4.4), squeeze=False)
    image = None
    for ax, s in zip(axes[0], slices, strict=True):
        image = ax.imshow(
            s.fraction.T,
            origin="lower",
            extent=[s.u[0], s.u[-1], s.v[0], s.v[-1]],
            cmap="viridis",
            vmin=0.0,
            vmax=1.0,
        )
        ax.plot(s.u[len(s.u) // 2], s.v[len(s.v) // 2], "+", color="white")  # the point sliced through
        ax.set_title(s.name, fontsize=10)
        ax.set_xlabel(f"{s.axes[0]} (m)")
        ax.set_ylabel(f"{s.axes[1]} (m)")
        ax.set_aspect("equal")
    bar = figure.colorbar(image, ax=axes[0].tolist(), shrink=0.85)
    bar.set_label("reachability (fraction of orientations)")
    figure.suptitle(title)
    return figure
