"""The command line as a user runs it: a subprocess, exit codes, one-line errors, no tracebacks."""

from __future__ import annotations

import json
import os
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
from support import ROOT, load_generated

from ikgen import kinematics as kin
from ikgen.spec import load_spec

SPEC_6R = str(ROOT / "specs" / "zyy_xyx_6r.yaml")
SPEC_2R = str(ROOT / "specs" / "planar_2r.yaml")


def ikgen(*args: str, cwd: Path | None = None) -> subprocess.CompletedProcess:
    """Run the installed ``ikgen`` command (or the module, from a source tree without install)."""
    exe = shutil.which("ikgen")
    command = [exe] if exe else [sys.executable, "-m", "ikgen.cli"]
    env = {**os.environ, "PYTHONPATH": str(ROOT)} if not exe else None
    return subprocess.run([*command, *args], capture_output=True, text=True, cwd=cwd, timeout=120, env=env)


def assert_user_error(done: subprocess.CompletedProcess, *needles: str) -> None:
    assert done.returncode == 2, done
    assert "Traceback" not in done.stderr + done.stdout
    lines = [line for line in done.stderr.splitlines() if line.strip()]
    assert len(lines) == 1, done.stderr
    for needle in needles:
        assert needle in lines[0], lines[0]


def test_generate_writes_an_importable_solver(tmp_path):
    done = ikgen("generate", SPEC_6R, "-o", str(tmp_path))
    assert done.returncode == 0, done.stderr
    assert "zyy_xyx_6r_ik.py" in done.stdout and "8 solutions" in done.stdout
    written = (tmp_path / "zyy_xyx_6r_ik.py").read_text()
    assert written == (ROOT / "generated" / "zyy_xyx_6r_ik.py").read_text()
    solver = load_generated("zyy_xyx_6r", tmp_path)
    assert len(solver.solve(solver.fk([0.1, 0.2, 0.3, 0.4, 0.5, 0.6]), ignore_limits=True)) == 8


def test_brackets_in_folder_names_and_derived_text_are_printed_as_they_are(tmp_path):
    """A folder named like rich markup ('[/x]' closes no tag) is written to and named as it is, and
    the text of a derivation with brackets in it (free=[v]) is printed whole."""
    folder = tmp_path / "o[" / "x]"
    done = ikgen("generate", SPEC_2R, "-o", str(folder))
    assert done.returncode == 0 and "Traceback" not in done.stderr, done.stderr
    assert f"wrote {folder / 'planar_2r_ik.py'}" in done.stdout
    panda = str(ROOT / "specs" / "franka_panda.yaml")
    for command in ("analyze", "explain"):
        done = ikgen(command, panda)
        assert done.returncode == 0 and "solve(T, free=[v])" in done.stdout, done.stdout


def test_generate_default_folder_is_generated(tmp_path):
    done = ikgen("generate", SPEC_2R, cwd=tmp_path)
    assert done.returncode == 0, done.stderr
    assert (tmp_path / "generated" / "planar_2r_ik.py").is_file()


def test_analyze_prints_relations_counting_rule_and_decomposition():
    done = ikgen("analyze", SPEC_6R, "--tol", "1e-7")
    assert done.returncode == 0, done.stderr
    out = done.stdout
    assert "1e-07" in out  # the tolerance is printed
    assert "2–3" in out and "parallel" in out and "intersecting" in out and "orthogonal" in out
    assert "n = m = 6: finitely many" in out
    assert "wrist-centre split" in out and "spherical wrist" in out


def test_analyze_redundant_and_unfit_robots_say_so(tmp_path):
    spec = tmp_path / "arm3.yaml"
    spec.write_text(
        "name: arm3\ntask: translation_xy2d\n"
        "hp: {H: [[0,0,1],[0,0,1],[0,0,1]], P: [[0,0,0],[1,0,0],[1,0,0],[1,0,0]]}\n"
    )
    done = ikgen("analyze", str(spec))
    assert done.returncode == 0, done.stderr
    assert "redundant, self-motion manifold of dimension 1" in done.stdout
    assert "joint 1 free" in done.stdout  # held, it leaves a planar 2R
    spec4 = tmp_path / "arm4.yaml"  # two joints too many: two end joints held leave a planar 2R
    spec4.write_text(
        "name: arm4\ntask: translation_xy2d\n"
        "hp: {H: [[0,0,1],[0,0,1],[0,0,1],[0,0,1]], P: [[0,0,0],[1,0,0],[1,0,0],[1,0,0],[1,0,0]]}\n"
    )
    done = ikgen("analyze", str(spec4))
    assert done.returncode == 0, done.stderr
    assert "dimension 2" in done.stdout and "joints 1 and 2 free" in done.stdout
    spec5 = tmp_path / "arm5.yaml"  # three too many: no closed form here
    spec5.write_text(
        "name: arm5\ntask: translation_xy2d\nhp: {H: [[0,0,1],[0,0,1],[0,0,1],[0,0,1],[0,0,1]], "
        "P: [[0,0,0],[1,0,0],[1,0,0],[1,0,0],[1,0,0],[1,0,0]]}\n"
    )
    done = ikgen("analyze", str(spec5))
    assert done.returncode == 0, done.stderr
    assert (
        "dimension 3" in done.stdout
        and "none fits" in done.stdout
        and "up to two joints held free" in done.stdout
    )


def test_explain_prints_the_law_of_cosines():
    done = ikgen("explain", SPEC_2R)
    assert done.returncode == 0, done.stderr
    assert "acos" in done.stdout and "±" in done.stdout and "q₂" in done.stdout


def test_explain_latex():
    done = ikgen("explain", SPEC_2R, "--latex")
    assert done.returncode == 0, done.stderr
    assert "\\operatorname{acos}" in done.stdout or "\\acos" in done.stdout


def test_solve_prints_every_solution():
    robot = load_spec(SPEC_6R)
    q = [0.3, -0.5, 0.9, 1.0, -0.7, 0.4]
    T = kin.fk(robot, q)
    done = ikgen("solve", SPEC_6R, "--pose", json.dumps(T.tolist()), "--json")
    assert done.returncode == 0, done.stderr
    result = json.loads(done.stdout)
    assert result["status"] == "finite"
    assert any(np.allclose(s, q, atol=1e-9) for s in result["solutions"])
    table = ikgen("solve", SPEC_6R, "--pose", " ".join(map(str, T.ravel())))
    assert table.returncode == 0 and "status finite" in table.stdout and "j6" in table.stdout


def test_solve_with_xyz_rpy_and_no_solution():
    done = ikgen("solve", SPEC_2R, "--xyz", "5", "0", "0")
    assert done.returncode == 0 and "no solution" in done.stdout


def test_solve_singular_family():
    done = ikgen("solve", SPEC_2R, "--xyz", "1.6", "0", "0")
    assert done.returncode == 0 and "singular pose" in done.stdout


def test_fk_prints_the_pose():
    done = ikgen("fk", SPEC_2R, "--q", "0,0")
    assert done.returncode == 0, done.stderr
    assert "1.600000000" in done.stdout


@pytest.mark.parametrize(
    "args, needles",
    [
        (("generate", "missing.yaml"), ("missing.yaml",)),
        (("generate", SPEC_2R, "--lang", "rust"), ("--lang", "rust")),
        (("solve", SPEC_2R, "--pose", "1 2 3"), ("--pose", "16 numbers")),
        (("solve", SPEC_6R, "--pose", json.dumps(np.diag([2.0, 1, 1, 1]).tolist())), ("orthonormal",)),
        (("solve", SPEC_2R), ("--pose",)),
        (("fk", SPEC_2R, "--q", "1"), ("--q", "2 joint values")),
        (("fk", SPEC_2R, "--q", "a,b"), ("--q", "numbers")),
    ],
)
def test_user_errors_are_one_line_exit_2(args, needles):
    assert_user_error(ikgen(*args), *needles)


def test_bad_spec_names_file_field_and_reason(tmp_path):
    spec = tmp_path / "bad.yaml"
    spec.write_text(
        "name: bad\ntask: translation3d\n"
        "hp: {H: [[0,0,1],[0,0,0],[0,1,0]], P: [[0,0,0],[0,0,0],[1,0,0],[1,0,0]]}\n"
    )
    for command in ("generate", "analyze", "explain"):
        assert_user_error(ikgen(command, str(spec)), "bad.yaml", "hp.H[1]", "zero")


def test_no_decomposition_is_a_clear_error_and_writes_nothing(tmp_path):
    spec = tmp_path / "offset_wrist.yaml"  # an offset wrist on a slide: no family, nor the general 6R
    spec.write_text(
        "name: offset_wrist\n"
        "hp:\n"
        "  H: [[0,0,1],[0,1,0],[0,1,0],[1,0,0],[0,1,0],[1,0,0]]\n"
        "  P: [[0,0,0.4],[0,0,0],[0.5,0,0],[0.3,0,0],[0.2,0,0.05],[0.1,0,0],[0.1,0,0]]\n"
        "joints: [{name: a}, {name: b, type: prismatic}, {name: c}, {name: d}, {name: e}, {name: f}]\n"
    )
    out = tmp_path / "out"
    done = ikgen("generate", str(spec), "-o", str(out), "--method", "analytic")
    assert_user_error(done, "offset_wrist.yaml", "spherical wrist")
    assert not out.exists() or not any(out.iterdir())
    # the default falls back to a numeric solver, and says why
    done = ikgen("generate", str(spec), "-o", str(out))
    assert done.returncode == 0, done.stderr
    assert "numeric solver (no closed form: no spherical wrist" in done.stdout
    assert load_generated("offset_wrist", out).METHOD == "numeric"


def test_help_lists_the_commands():
    done = ikgen("--help")
    assert done.returncode == 0
    for command in ("generate", "analyze", "explain", "solve", "fk"):
        assert command in done.stdout


def test_unknown_option_is_a_usage_error_without_traceback():
    done = ikgen("solve", SPEC_2R, "--bogus")
    assert done.returncode == 2 and "No such option" in done.stderr and "Traceback" not in done.stderr


def test_solve_with_the_compiled_c_solver():
    robot = load_spec(SPEC_6R)
    T = kin.fk(robot, [0.3, -0.5, 0.9, 1.0, -0.7, 0.4])
    python = json.loads(ikgen("solve", SPEC_6R, "--pose", json.dumps(T.tolist()), "--json").stdout)
    c = json.loads(ikgen("solve", SPEC_6R, "--pose", json.dumps(T.tolist()), "--json", "--lang", "c").stdout)
    assert c["status"] == python["status"]
    assert np.allclose(c["solutions"], python["solutions"], atol=1e-12, rtol=0)


URDF_6R = str(ROOT / "tests" / "data" / "urdf" / "arm6.urdf")


def test_import_writes_a_spec_that_generates(tmp_path):
    spec = tmp_path / "arm6.yaml"
    done = ikgen("import", URDF_6R, "--base", "base_link", "--tip", "tool0", "-o", str(spec))
    assert done.returncode == 0, done.stderr
    assert "6 joints" in done.stdout
    robot = load_spec(spec)
    assert robot.dof == 6 and robot.task.kind == "transform6d"
    analyzed = ikgen("analyze", str(spec))
    assert analyzed.returncode == 0 and "decomposition" in analyzed.stdout


def test_import_rejects_a_missing_link_in_one_line(tmp_path):
    out = tmp_path / "never.yaml"
    done = ikgen("import", URDF_6R, "--base", "base_link", "--tip", "tool9", "-o", str(out))
    assert_user_error(done, "arm6.urdf", "--tip", "tool9")
    assert not out.exists()


def test_analyze_reports_how_far_snapping_moved_each_axis(tmp_path):
    text = (
        Path(SPEC_6R)
        .read_text()
        .replace("axis: [1, 0, 0], limits: [-3.1, 3.1]", "axis: [1, 2e-7, 0], limits: [-3.1, 3.1]")
    )
    spec = tmp_path / "tilted.yaml"
    spec.write_text(text)
    done = ikgen("analyze", str(spec))
    assert done.returncode == 0, done.stderr
    assert "snapped to the exact model" in done.stdout
    assert "joint 4: turned 2e-07 rad" in done.stdout


def test_a_ros_style_ur5_urdf_imports_generates_and_verifies(tmp_path):
    """Rounded rpy and 1e-11 offsets: snapped to the exact three-parallel model, polished on the true fk."""
    spec = tmp_path / "ur5.yaml"
    urdf = str(ROOT / "tests" / "data" / "urdf" / "ur5_ros.urdf")
    assert ikgen("import", urdf, "--base", "base_link", "--tip", "tool0", "-o", str(spec)).returncode == 0
    analyzed = ikgen("analyze", str(spec))
    assert "three parallel axes 2 ∥ 3 ∥ 4" in analyzed.stdout
    assert "snapped to the exact model" in analyzed.stdout
    done = ikgen("verify", str(spec), "--samples", "10", "--starts", "2")
    assert done.returncode == 0, done.stdout


# ---------------------------------------------------------------------------------------------
# fk prints what solve reads; solve's flags; files and folders.


def _local_point_spec(folder: Path) -> Path:
    """The shipped 6R arm with its task on a point of the tool frame, off the flange axis."""
    text = (
        Path(SPEC_6R)
        .read_text()
        .replace("task: transform6d", "task: {type: transform6d, local_point: [0.05, -0.02, 0.1]}")
    )
    assert "local_point" in text
    path = folder / "tool_point.yaml"
    path.write_text(text)
    return path


def test_fk_prints_the_task_frame_and_solve_finds_q_again(tmp_path):
    """Property over random q within the limits: the pose `ikgen fk --json` prints, fed to
    `ikgen solve --pose`, gives a solution set containing q (in-process, to keep it quick)."""
    from typer.testing import CliRunner

    from ikgen.cli import app

    spec = _local_point_spec(tmp_path)
    robot = load_spec(spec)
    runner, rng = CliRunner(), np.random.default_rng(11)
    for _ in range(6):
        q = kin.random_configuration(robot, rng)
        shown = runner.invoke(app, ["fk", str(spec), "--q", json.dumps(q.tolist()), "--json"])
        assert shown.exit_code == 0, shown.output
        pose = np.array(json.loads(shown.stdout))
        assert np.abs(pose - kin.task_frames(robot, q)[0]).max() < 1e-15
        assert np.abs(pose - kin.fk(robot, q)).max() > 0.01  # the tool pose is not what solve reads
        done = runner.invoke(app, ["solve", str(spec), "--pose", shown.stdout, "--json", "--all-turns"])
        assert done.exit_code == 0, done.output
        solutions = json.loads(done.stdout)["solutions"]
        assert any(kin.same_configuration(robot, s, q, tol=1e-9) for s in solutions), (q, solutions)


def test_fk_table_names_the_frame():
    done = ikgen("fk", str(ROOT / "specs" / "cup_place.yaml"), "--q", "0.1,0.2,0.3,0.4,0.5,0.6")
    assert done.returncode == 0, done.stderr
    assert "cup_place: tool at local point (0, 0, -0.06) pose" in done.stdout


def test_solve_ignore_limits_lists_every_branch():
    robot = load_spec(SPEC_6R)
    T = kin.fk(robot, [0.3, -0.5, 0.9, 1.0, -0.7, 0.4])
    pose = json.dumps(T.tolist())
    within = json.loads(ikgen("solve", SPEC_6R, "--pose", pose, "--json").stdout)["solutions"]
    every = json.loads(ikgen("solve", SPEC_6R, "--pose", pose, "--json", "--ignore-limits").stdout)[
        "solutions"
    ]
    assert len(every) == 8 > len(within)
    limits = robot.limits_or_default()
    assert any(not all(lo <= v <= hi for v, (lo, hi) in zip(s, limits, strict=True)) for s in every)
    assert all(kin.pose_error(robot, s, T)[0] < 1e-9 for s in every)


def test_a_failed_write_leaves_no_output_folder(tmp_path):
    out = tmp_path / "new" / ("x" * 300)  # ENAMETOOLONG once write_files makes its files
    assert_user_error(ikgen("generate", SPEC_2R, "-o", str(out)), "-o: cannot write to", "too long")
    assert list(tmp_path.iterdir()) == []
    url = tmp_path / "spec" / ("y" * 300 + ".yaml")
    done = ikgen("import", URDF_6R, "--base", "base_link", "--tip", "tool0", "-o", str(url))
    assert_user_error(done, "-o: cannot write", "too long")
    assert list(tmp_path.iterdir()) == []


def test_a_bad_ikgen_cache_is_one_line(tmp_path):
    blocker = tmp_path / "a_file"
    blocker.write_text("")
    env = {**os.environ, "IKGEN_CACHE": str(blocker / "cache")}
    exe = shutil.which("ikgen") or "ikgen"
    done = subprocess.run(
        [exe, "solve", SPEC_2R, "--xyz", "1", "0", "0", "--lang", "c"],
        capture_output=True,
        text=True,
        env=env,
    )
    assert_user_error(done, f"IKGEN_CACHE ({blocker / 'cache'}): Not a directory")


@pytest.mark.parametrize("command", ["generate", "analyze", "explain", "fk", "solve", "verify"])
def test_a_folder_or_missing_file_as_the_spec_is_one_line(tmp_path, command):
    extra = {"fk": ["--q", "0,0"], "solve": ["--xyz", "1", "0", "0"]}.get(command, [])
    assert_user_error(ikgen(command, str(tmp_path), *extra), f"{tmp_path}: cannot read file (Is a directory)")
    missing = tmp_path / "no such.yaml"
    assert_user_error(ikgen(command, str(missing), *extra), f"{missing}: file not found")


def test_a_bad_spec_is_reported_before_sympy_is_imported(tmp_path):
    """The command line imports the derivation (and sympy, half a second) only when a command derives:
    a spec error is reported without it."""
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [\n")
    code = (
        "import sys\nfrom ikgen import cli\nsys.argv = ['ikgen', sys.argv[2], sys.argv[1]]\n"
        "try:\n    cli.main()\nexcept SystemExit as exc:\n    print(exc.code, 'sympy' in sys.modules)\n"
    )
    env = {**os.environ, "PYTHONPATH": str(ROOT)}
    for command in ("analyze", "generate", "solve", "explain", "verify"):
        done = subprocess.run(
            [sys.executable, "-c", code, str(bad), command], capture_output=True, text=True, env=env
        )
        assert done.stdout.split() == ["2", "False"], (command, done.stdout + done.stderr)
