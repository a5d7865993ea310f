"""Issue 16: the pictures. The stick figure is the robot (its ends are the forward kinematics, its
links rigid), the branch flags tell the solutions of a pose apart, the 3D page and the report
carry every solution and escape what the spec says, the figures are drawn from the right data
(a planar arm's solution counts, CCD's descent, Newton's convergence), and the page renders in a
headless Chromium with no console error and a canvas that is not blank."""

from __future__ import annotations

import io
import json
import math
import re
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from support import ROOT, load_generated, unit

from ikgen import iterative
from ikgen import kinematics as kin
from ikgen.model import Joint, Robot
from ikgen.reachability import ReachMap, manipulability, plan_map, planar_region, reach_map, reach_radius
from ikgen.spec import load_spec
from ikgen.view import figures
from ikgen.view.browser import PALETTE, show_page
from ikgen.view.report import explain_page, find_browser, mathml
from ikgen.view.scene import branch_label, draw

HOSTILE = '</script><script>alert("x")</script><img src=x onerror=alert(1)>{{7*7}}'
# arms whose eight branches are shoulder × elbow × wrist (a general 6R's up to 16 are not)
SPHERICAL_WRIST_AND_UR = ["puma560", "abb_irb120", "kuka_kr6_r900", "ur5", "ur10e", "staubli_tx2_60"]


def random_arm(seed: int, prismatic: bool = False) -> Robot:
    rng = np.random.default_rng(seed)
    H = np.array([unit(rng.standard_normal(3)) for _ in range(6)])
    P = rng.uniform(-0.5, 0.5, (7, 3))
    kinds = ["revolute"] * 6
    if prismatic:
        kinds[2] = "prismatic"
    joints = tuple(Joint(f"j{i + 1}", kind) for i, kind in enumerate(kinds))
    return Robot(name=f"random_{seed}", H=H, P=P, joints=joints)


@settings(max_examples=25, deadline=None, derandomize=True)
@given(seed=st.integers(0, 10_000), prismatic=st.booleans(), scale=st.floats(0.0, 3.0))
def test_the_stick_figure_is_the_robot(seed, prismatic, scale):
    """The figure ends at the tool pose fk(q), its links join end to start, and a link between
    two revolute joints keeps its length in every configuration (links are rigid)."""
    robot = random_arm(seed, prismatic)
    rng = np.random.default_rng(seed + 1)
    q0, q1 = (scale * rng.uniform(-np.pi, np.pi, 6) for _ in range(2))
    a, b = draw(robot, q0), draw(robot, q1)
    for drawn, q in ((a, q0), (b, q1)):
        assert np.allclose(drawn.tool, kin.fk(robot, q), atol=1e-12)
        for before, after in zip(drawn.links, drawn.links[1:], strict=False):
            assert np.allclose(before.end, after.start, atol=1e-12)
    slides = {i for i, j in enumerate(robot.joints) if not j.revolute}
    length = lambda link: np.linalg.norm(link.end - link.start)  # noqa: E731
    rigid = [k for k in range(len(a.links)) if not slides & {k - 1, k - 2, k}]
    assert rigid, "some link lies between two revolute joints"
    for k in rigid:
        assert length(a.links[k]) == pytest.approx(length(b.links[k]), abs=1e-12)


@pytest.mark.parametrize("name", SPHERICAL_WRIST_AND_UR)
def test_branch_flags_tell_the_eight_solutions_apart(name):
    """The shoulder, elbow and wrist flags name each of the eight branches of a generic pose once
    (a wrong flag would give two solutions the same name), on several random poses."""
    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    module = load_generated(name)
    rng = np.random.default_rng(5)
    checked = 0
    for _ in range(6):
        q = rng.uniform(-2.5, 2.5, 6)
        result = module.solve_all(kin.fk(robot, q).tolist(), ignore_limits=True)
        if len(result.solutions) != 8 or result.singular:
            continue
        labels = [branch_label(robot, s) for s in result.solutions]
        assert len(set(labels)) == 8, labels
        assert all(len(label.split(", ")) == 3 for label in labels), labels
        checked += 1
    assert checked >= 3


def test_planar_elbow_flags():
    robot = load_spec(ROOT / "specs" / "planar_2r.yaml")
    module = load_generated("planar_2r")
    target = kin.task_frames(robot, [0.4, 1.1])[0]
    labels = {branch_label(robot, s) for s in module.solve_all(target.tolist()).solutions}
    assert labels == {"elbow ccw", "elbow cw"}


def _page_data(page: str) -> dict:
    match = re.search(r"const scene = (\{.*?\});\n", page)
    assert match, "the scene's commands are in the page"
    return json.loads(match.group(1))


def _hostile(robot: Robot) -> Robot:
    joints = tuple(Joint(HOSTILE + j.name, j.kind, j.limits) for j in robot.joints)
    return Robot(name=HOSTILE, H=robot.H, P=robot.P, joints=joints, R_tool=robot.R_tool, task=robot.task)


def test_the_3d_page_holds_every_solution_and_escapes_the_spec():
    robot = _hostile(load_spec(ROOT / "specs" / "puma560.yaml"))
    module = load_generated("puma560")
    T = kin.fk(robot, [0.3, -0.5, 0.4, 0.2, 0.7, 0.1])
    solutions = module.solve_all(T.tolist(), ignore_limits=True).solutions
    page = show_page(robot, solutions, T)
    assert HOSTILE not in page and "alert(1)>" not in page and "49" not in _visible_text(page)
    assert page.count('name="solution"') == len(solutions) + 1  # one radio each, and "all"
    data = _page_data(page)
    assert data["count"] == len(solutions)
    folders = {c["path"].split("/")[2] for c in data["commands"] if c["path"].startswith("/solutions/")}
    assert folders == {str(k) for k in range(1, len(solutions) + 1)}
    for c in data["commands"]:
        if c["type"] == "set_transform":
            M = np.array(c["matrix"]).reshape(4, 4).T
            assert np.allclose(M[:3, :3].T @ M[:3, :3], np.eye(3), atol=1e-8)
    assert show_page(robot, solutions, T) == page, "the same solutions give the same page"


def _visible_text(page: str) -> str:
    return re.sub(r"<script>.*?</script>", "", page, flags=re.S)


def test_the_report_has_the_derivation_typeset_and_escapes_the_spec():
    from ikgen.generate import build

    robot = load_spec(ROOT / "specs" / "ur5.yaml")
    plan = build(robot, "python", check=False).plan
    page = explain_page(_hostile(robot), plan, 1e-5)
    assert HOSTILE not in page
    assert page.count("<math") == sum(len(s.equations) for s in plan.derivation) > 0
    assert page.count('<li class="step">') == len(plan.derivation)
    assert page.count("<svg") == 1 and "<script" not in page
    rows = re.search(r"<h2>Axis relations</h2>(.*?)</table>", page, re.S).group(1)
    assert rows.count("<tr>") == 1 + 15  # the header and every pair of six axes


def test_mathml_names_atan2_and_stretches_brackets():
    import sympy as sp

    x, y = sp.symbols("x y")
    assert "<mi>atan2</mi>" in mathml(sp.atan2(y, x))
    assert mathml(sp.Matrix([x, y])).count('stretchy="true"') == 2


def test_planar_region_counts_two_solutions_inside_the_annulus_and_none_outside():
    robot = load_spec(ROOT / "specs" / "planar_2r.yaml")
    module = load_generated("planar_2r")
    l1, l2 = (float(np.linalg.norm(robot.P[k])) for k in (1, 2))
    target = kin.task_frames(robot, [0.2, 0.9])[0]
    region = planar_region(robot, lambda pose: module.solve_all(pose, ignore_limits=True), target, grid=41)
    for i, u in enumerate(region.u):
        for j, v in enumerate(region.v):
            r = math.hypot(u, v)
            if abs(l1 - l2) + 1e-3 < r < l1 + l2 - 1e-3:
                assert region.counts[i, j] == 2, (u, v)
            elif r > l1 + l2 + 1e-3 or r < abs(l1 - l2) - 1e-3:
                assert region.counts[i, j] == 0, (u, v)
    figure = figures.planar_solutions(robot, region, module.solve_all(target.tolist()).solutions, target)
    _assert_png(figure)


def _map_job(name: str, resolution: float, orientations: int):
    from ikgen.generate import build

    robot = load_spec(ROOT / "specs" / f"{name}.yaml")
    files = build(robot, "c", check=False).files
    return robot, plan_map(robot, files, "c", resolution, orientations, 3, True)


def test_reach_map_voxels_are_the_solver_at_their_centres():
    """Each voxel's numbers are the solver's at its centre and orientations (the chunks land in
    their voxels), every voxel beyond the reach is empty, and the map round-trips through .npz."""
    robot, job = _map_job("ur5", 0.2, 4)
    result = reach_map(job, chunk=97)  # a chunk size that cuts rows and planes
    module = load_generated("ur5")
    rng = np.random.default_rng(0)
    reached = np.argwhere(result.reachable > 0)
    picks = [tuple(v) for v in reached[rng.choice(len(reached), 6, replace=False)]]
    picks += [tuple(rng.integers(0, n) for n in result.shape) for _ in range(6)]
    for ijk in picks:
        centre = result.origin + result.resolution * np.array(ijk)
        counts = []
        for R in result.orientations:
            T = np.eye(4)
            T[:3, :3], T[:3, 3] = R, centre
            counts.append(len(module.solve_all(T.tolist()).solutions))
        assert result.reachable[ijk] == np.mean(np.array(counts) > 0), ijk
        assert result.solutions[ijk] == pytest.approx(np.mean(counts)), ijk
        assert (result.manipulability[ijk] > 0) == (max(counts) > 0)
    centres = np.stack(np.meshgrid(*(result.axis(d) for d in range(3)), indexing="ij"), axis=-1)
    far = np.linalg.norm(centres - robot.joint_points()[0], axis=-1) > reach_radius(robot)
    assert far.any() and not result.reachable[far].any()
    buffer = io.BytesIO()
    result.save(buffer)
    buffer.seek(0)
    again = ReachMap.load(buffer)
    assert np.array_equal(again.manipulability, result.manipulability) and again.shape == result.shape
    _assert_png(figures.reach_slices(robot, result.slices(result.centroid()), "ur5"))


def test_manipulability_is_the_jacobian_determinant_for_a_6r():
    robot = load_spec(ROOT / "specs" / "puma560.yaml")
    Q = np.random.default_rng(2).uniform(-2, 2, (5, 6))
    expected = [abs(np.linalg.det(kin.jacobian(robot, q))) for q in Q]
    assert np.allclose(manipulability(robot, Q), expected, rtol=1e-9, atol=1e-15)


def test_reach_map_on_dask_is_the_same_on_one_worker_and_two():
    from dask.distributed import Client, LocalCluster

    _, job = _map_job("puma560", 0.25, 3)
    here = reach_map(job, chunk=200)
    maps = []
    for workers in (1, 2):
        with (
            LocalCluster(
                n_workers=workers, threads_per_worker=1, processes=True, dashboard_address=None
            ) as c,
            Client(c) as client,
        ):
            maps.append(reach_map(job, client, chunk=200))
            if workers == 2:  # again on the same cluster (the first run's data freed meanwhile)
                maps.append(reach_map(job, client, chunk=200))
    for m in maps:
        for field in ("reachable", "solutions", "manipulability"):
            assert np.array_equal(getattr(m, field), getattr(here, field)), field


@settings(max_examples=6, deadline=None, derandomize=True)
@given(seed=st.integers(0, 10_000))
def test_ccd_never_climbs_and_newton_converges_quadratically(seed):
    """CCD's matched points never move away from their targets (each step is its joint's best
    move); Newton from a start near a solution reaches 1e-12 with the error squared each step."""
    robot = random_arm(seed)
    rng = np.random.default_rng(seed)
    q = rng.uniform(-np.pi, np.pi, 6)
    T = kin.fk(robot, q)
    trace = iterative.ccd(robot, T, q + rng.uniform(-0.5, 0.5, 6), iterations=30)
    s = 0.2 * robot.length_scale()
    goal = iterative._tool_points(T[:3, :3], T[:3, 3], s)
    distance = [np.sum((iterative._tool_points(*_Rp(robot, x), s) - goal) ** 2) for x in trace.history]
    assert all(b <= a + 1e-12 for a, b in zip(distance, distance[1:], strict=False))
    assert distance[-1] < distance[0]
    newton = iterative.newton(robot, T, q + rng.uniform(-0.02, 0.02, 6))
    assert newton.converged(1e-12) and newton.iterations <= 8
    errors = np.hypot(newton.position, newton.rotation)
    # quadratic: from 1e-3 to 1e-12 in at most four steps (a linear rate of 0.1 would take nine)
    assert int(np.argmax(errors <= 1e-12)) - int(np.argmax(errors < 1e-3)) <= 4, errors
    _assert_png(figures.convergence([trace, newton], "traces"))


def _Rp(robot, q):
    T = kin.fk(robot, q)
    return T[:3, :3], T[:3, 3]


def test_figures_of_solutions_and_a_path_render():
    from ikgen import motion

    robot = load_spec(ROOT / "specs" / "ur5.yaml")
    module = load_generated("ur5")
    T = kin.fk(robot, [0.1, -1.0, 1.0, -1.0, -1.5, 0.3])
    _assert_png(figures.robot_3d(robot, module.solve_all(T.tolist()).solutions, T))
    T2 = kin.fk(robot, [0.8, -1.2, 1.3, -1.0, -1.2, 0.3])
    path = motion.follow(module, motion.straight_line(T, T2, 10), [0.1, -1.0, 1.0, -1.0, -1.5, 0.3])
    _assert_png(figures.path_trace(robot, path.q, path.events, "path"))


def _assert_png(figure) -> None:
    buffer = io.BytesIO()
    figures.save(figure, buffer, "png")
    data = buffer.getvalue()
    assert data.startswith(b"\x89PNG") and len(data) > 5000


def _cli(*args: str, cwd: Path) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "ikgen.cli", *args], capture_output=True, text=True, cwd=cwd)


def test_cli_writes_the_view_the_report_and_the_figures(tmp_path):
    spec = str(ROOT / "specs" / "planar_2r.yaml")
    done = _cli("show", spec, "--xyz", "0.5", "0.3", "0", "-o", "v.html", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert "2 solution(s)" in done.stdout and (tmp_path / "v.html").stat().st_size > 100_000
    done = _cli("explain", spec, "--html", cwd=tmp_path)
    assert done.returncode == 0 and (tmp_path / "planar_2r_report.html").is_file(), done.stderr
    done = _cli("solve", spec, "--xyz", "0.5", "0.3", "0", "--plot", "s.svg", cwd=tmp_path)
    assert done.returncode == 0 and (tmp_path / "s.svg").read_text().lstrip().startswith("<?xml")
    puma = str(ROOT / "specs" / "puma560.yaml")
    done = _cli(
        "converge",
        puma,
        *["--xyz", "0.5", "0.2", "0.3", "--rpy", "0", "1.5", "0", "--plot", "c.png"],
        cwd=tmp_path,
    )
    assert done.returncode == 0 and "Newton" in done.stdout, done.stderr
    options = [
        "--resolution",
        "0.3",
        "--orientations",
        "2",
        "--workers",
        "1",
        "-o",
        "m.npz",
        "--plot",
        "m.png",
    ]
    done = _cli("reach", str(ROOT / "specs" / "ur5.yaml"), *options, cwd=tmp_path)
    assert done.returncode == 0 and "voxels reached" in done.stdout, done.stderr
    assert ReachMap.load(tmp_path / "m.npz").shape == (10, 10, 10)
    done = _cli(
        "reach",
        str(ROOT / "specs" / "ur5.yaml"),
        *["--resolution", "0.6", "--lang", "python", "--workers", "1"],
        cwd=tmp_path,
    )
    assert done.returncode == 0 and "voxels reached" in done.stdout, (
        done.stderr
    )  # poses without a solution too
    names = ["c.png", "m.npz", "m.png", "planar_2r_report.html", "s.svg", "v.html"]
    assert sorted(p.name for p in tmp_path.iterdir()) == names


def test_cli_draws_the_stops_and_the_unreachable(tmp_path):
    """A path that stops is drawn up to the stop (exit 2, the reason named); an unreachable pose is
    drawn as the target alone (solve --plot) or beside the robot at q = 0 in grey (show)."""
    puma = str(ROOT / "specs" / "puma560.yaml")
    near, far = "1 0 0 0.4 0 1 0 0.1 0 0 1 0.3 0 0 0 1", "1 0 0 5 0 1 0 0 0 0 1 0 0 0 0 1"
    for start, end, name in ((near, far, "a.png"), (far, near, "b.png")):
        done = _cli("path", puma, "--from", start, "--to", end, "--plot", name, cwd=tmp_path)
        assert done.returncode == 2 and "unreachable" in done.stderr and f"drawn in {name}" in done.stderr
        assert (tmp_path / name).stat().st_size > 5000
    done = _cli("solve", puma, "--xyz", "5", "0", "0", "--plot", "s.png", cwd=tmp_path)
    assert done.returncode == 0 and (tmp_path / "s.png").is_file(), done.stderr
    done = _cli("show", puma, "--xyz", "5", "0", "0", "-o", "u.html", cwd=tmp_path)
    page = (tmp_path / "u.html").read_text()
    assert done.returncode == 0 and "no solution reaches the target" in page
    assert "/robot at q = 0/" in page and _page_data(page)["count"] == 0


@pytest.mark.parametrize(
    "args, message",
    [
        (["solve", "planar_2r", "--xyz", "0.5", "0.3", "0", "--plot", "s.gif"], "--plot: s.gif: write .png"),
        (["show", "planar_2r", "-o", "v.txt"], "-o: v.txt: write an .html file"),
        (["show", "planar_2r", "--q", "1 2 3"], "--q: expected 2 joint values, got 3"),
        (["explain", "planar_2r", "-o", "r.html"], "-o: the report's file: give --html or --pdf"),
        (["explain", "planar_2r", "--html", "-o", "r.pdf"], "-o: r.pdf: a .html file for --html"),
        (
            ["converge", "planar_2r", "--xyz", "1", "0", "0"],
            "converge compares the methods on full tool poses",
        ),
        (["reach", "spider_planar"], "reach samples one target frame"),
        (["show", "planar_2r", "--xyz", "0.5", "0.3", "0", "-o", "no/v.html"], "-o: no/v.html: no folder"),
        (["solve", "planar_2r", "--xyz", "1 2", "3", "0"], "--xyz: expected 3 numbers, got 4"),
        (
            ["solve", "puma560", "--xyz", "0.5", "0", "0", "--rpy", "1 2", "3", "4"],
            "--rpy: expected 3 numbers",
        ),
        (
            ["converge", "puma560", "--pose", "0 0 0 0.5 0 0 0 0 0 0 0 0 0 0 0 1"],
            "--pose: not a rigid transform",
        ),
        (["reach", "puma560", "--resolution", "1e-9"], "--resolution: 1e-09 m gives"),
        (["reach", "pan_tilt"], "reach maps where the tool point goes"),
        (["reach", "puma560", "--plot", "no/r.png"], "--plot: no/r.png: no folder"),
        (
            [
                "path",
                "puma560",
                "--from",
                "1 0 0 0.4 0 1 0 0.1 0 0 1 0.3 0 0 0 1",
                "--to",
                "1 0 0 0.4 0 1 0 0 0 0 1 0.3 0 0 0 1",
                "--plot",
                "p.png",
                "-o",
                "no/q.csv",
            ],
            "-o: no/q.csv: no folder",
        ),
        (
            ["show", "puma560", "--q", "0 0 0 0 0 0", "--rpy", "0", "0", "0"],
            "--q: give either a configuration",
        ),
        (["explain", "planar_2r", "--pdf", "-o", "r.html"], "-o: r.html: a .pdf file for --pdf"),
        (
            ["reach", "puma560", "--scheduler", "ucx://127.0.0.1:1"],
            "--scheduler: ucx://127.0.0.1:1: give a tcp://",
        ),
        (["reach", "puma560", "--resolution", "1e-300"], "gives about 1e900 voxels"),
        (["reach", "puma560", "-o", "/proc/m.npz"], "-o: cannot write to /proc"),
        (["reach", "cup_transit"], "not direction3d"),
    ],
)
def test_cli_view_errors_are_one_line_and_write_nothing(tmp_path, args, message):
    args = [args[0], str(ROOT / "specs" / f"{args[1]}.yaml"), *args[2:]]
    done = _cli(*args, cwd=tmp_path)
    assert done.returncode == 2, done.stdout + done.stderr
    assert message in done.stderr and len(done.stderr.strip().splitlines()) == 1, done.stderr
    assert not list(tmp_path.iterdir())


CHROMIUM_FLAGS = [
    "--no-sandbox",
    "--disable-gpu",
    "--use-angle=swiftshader",
    "--enable-unsafe-swiftshader",
    "--disable-background-networking",
    "--disable-component-update",
    "--disable-sync",
    "--no-first-run",
]


@pytest.mark.skipif(find_browser() is None, reason="no Chromium (.ci/run installs Debian's chromium)")
def test_the_3d_page_renders_in_headless_chromium(tmp_path):
    """No console error, a canvas that is not blank (many colours, every solution's among them),
    and choosing one solution hides the others; the screenshot is saved next to the page."""
    sync_api = pytest.importorskip("playwright.sync_api")
    robot = load_spec(ROOT / "specs" / "puma560.yaml")
    T = kin.fk(robot, [0.3, -0.5, 0.4, 0.2, 0.7, 0.1])
    solutions = load_generated("puma560").solve_all(T.tolist(), ignore_limits=True).solutions
    page_file = tmp_path / "puma560.html"
    page_file.write_text(show_page(robot, solutions, T), encoding="utf-8")
    problems = []
    with sync_api.sync_playwright() as p:
        browser = p.chromium.launch(executable_path=find_browser(), args=CHROMIUM_FLAGS)
        page = browser.new_page(viewport={"width": 1000, "height": 700})
        page.on("console", lambda m: problems.append(m.text) if m.type == "error" else None)
        page.on("pageerror", lambda e: problems.append(str(e)))
        page.goto(page_file.as_uri())
        page.wait_for_function("document.querySelector('canvas') !== null")
        page.wait_for_timeout(800)
        page.screenshot(path=str(tmp_path / "puma560.png"))
        panel = "document.getElementById('solutions').style.display"
        page.evaluate(f"{panel} = 'none'")  # the canvas alone: the list's swatches have the colours too
        page.wait_for_timeout(100)
        shot = tmp_path / "canvas.png"
        page.screenshot(path=str(shot))
        page.evaluate(f"{panel} = ''")
        page.check("input[name=solution][value='3']")
        visible = page.evaluate(
            "[1, 2, 3, 4].map(k => viewer.scene_tree.find(['solutions', String(k)]).object.visible)"
        )
        browser.close()
    assert not problems, problems
    assert visible == [False, False, True, False]
    from PIL import Image

    pixels = np.asarray(Image.open(shot).convert("RGB"))
    colours = {tuple(c) for c in pixels.reshape(-1, 3)[::7]}
    assert len(colours) > 200, "a blank or flat canvas"
    for colour in PALETTE[: len(solutions)]:
        rgb = np.array([(colour >> 16) & 255, (colour >> 8) & 255, colour & 255])
        near = np.abs(pixels.astype(int) - rgb).sum(axis=2) < 90
        assert near.sum() > 20, f"solution colour #{colour:06x} not drawn"


def test_show_without_o_serves_the_page_on_localhost(tmp_path):
    """The page is served at the address printed (and the browser asked to open it: here a command
    that does nothing), 404 elsewhere, until the process is stopped."""
    import os
    import urllib.error
    import urllib.request

    env = {**os.environ, "BROWSER": "true"}
    command = [sys.executable, "-m", "ikgen.cli", "show", str(ROOT / "specs" / "planar_2r.yaml")]
    with subprocess.Popen(command, stdout=subprocess.PIPE, text=True, cwd=tmp_path, env=env) as server:
        try:
            line = server.stdout.readline()
            url = re.search(r"http://127\.0\.0\.1:\d+/", line).group()
            page = urllib.request.urlopen(url, timeout=30).read().decode()
            assert "const scene" in page and "planar_2r" in page
            with pytest.raises(urllib.error.HTTPError):
                urllib.request.urlopen(url + "elsewhere", timeout=30)
        finally:
            server.terminate()
    assert not list(tmp_path.iterdir())


@pytest.mark.skipif(find_browser() is None, reason="no Chromium (.ci/run installs Debian's chromium)")
def test_explain_pdf(tmp_path):
    done = _cli("explain", str(ROOT / "specs" / "planar_2r.yaml"), "--pdf", "-o", "r.pdf", cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "r.pdf").read_bytes().startswith(b"%PDF")
    assert sorted(p.name for p in tmp_path.iterdir()) == ["r.pdf"]
