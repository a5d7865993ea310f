"""Spec in, solver out: derivation, rendering, a self-check, and an all-or-nothing write."""

from __future__ import annotations

import os
import shutil
import tempfile
import types
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from .analysis import DEFAULT_TOL
from .codegen.c import render_c
from .codegen.python import load_module, render_python
from .derive import derive
from .model import Robot
from .plan import SolutionPlan

LANGUAGES = ("python", "c")


class GenerationError(Exception):
    """The derived solver failed its own check; nothing was written."""


@dataclass
class Generated:
    plan: SolutionPlan
    files: dict[str, str]  # file name -> source text
    module: types.ModuleType  # the Python solver, loaded (also for lang="c": the self-check runs on it)


def build(
    robot: Robot, lang: str = "python", tol: float = DEFAULT_TOL, check: bool = True, method: str = "auto"
) -> Generated:
    """Derive and render the solver of ``robot``; with ``check``, verify it before returning.

    ``method``: "auto" (a closed form where one fits, else numeric), "analytic" or "numeric".
    Under "auto" a closed form that fails its self-check gives way to the numeric solver, whose
    derivation says why (``plan.derivation[0]``); only a numeric solver that fails too is an error.
    """
    if lang not in LANGUAGES:
        raise ValueError(f"--lang: unknown language {lang!r}; choose from {', '.join(LANGUAGES)}")
    plan = derive(robot, tol, method)
    source = render_python(plan)
    module = load_module(source, f"{robot.name}_ik")
    if check:
        problems = self_check(robot, module)
        if problems and method == "auto" and plan.method != "numeric":
            why = f"the closed form ({plan.pattern}) failed its self-check: {problems[0]}"
            plan = derive(robot, tol, "numeric", reason=why)
            source = render_python(plan)
            module = load_module(source, f"{robot.name}_ik")
            problems = self_check(robot, module)
        _fail_on(robot, problems)
    files = {f"{robot.name}_ik.py": source} if lang == "python" else render_c(plan)
    return Generated(plan, files, module)


def check_c(robot: Robot, files: dict[str, str]) -> list[str]:
    """Compile the C files in a scratch folder and run the self-check on the compiled solver."""
    from .native import load_compiled

    with tempfile.TemporaryDirectory() as tmp:
        write_files(files, tmp)
        return self_check(robot, load_compiled(Path(tmp), robot.name))


def _fail_on(robot: Robot, problems: list[str]) -> None:
    if problems:
        raise GenerationError(
            f"{robot.source}: the derived solver failed its self-check ({problems[0]}); nothing was written"
        )


def self_check(robot: Robot, module: types.ModuleType, samples: int = 24, seed: int = 1) -> list[str]:
    """Seeded random configurations: generated fk = model fk, every solution reproduces the pose,
    and the configuration that made the pose is among the solutions."""
    from .kinematics import pose_error, random_configuration, same_configuration, task_frames
    from .numeric import reachable_target

    rng = np.random.default_rng(seed)
    problems = []
    scale = robot.length_scale()
    recovered = 0
    numeric = (
        getattr(module, "METHOD", "closed form") == "numeric"
    )  # one solution a call: found, not recovered
    tried = 0
    for _ in range(samples):
        q = random_configuration(robot, rng)
        frames = task_frames(robot, q)
        if np.abs(np.array(module.fk(list(q))).reshape(-1, 4, 4) - frames).max() > 1e-9 * max(scale, 1.0):
            problems.append(f"generated fk differs from the model at q = {np.round(q, 6).tolist()}")
            break
        reached = reachable_target(robot, q)
        if reached is None:
            continue
        q, T = reached
        try:
            result = module.solve_all(T.tolist(), ignore_limits=True)
        except ValueError:  # a target the task cannot read (an angle measured along its own axis)
            continue
        tried += 1
        solutions = result.solutions
        for s in solutions:
            ep, er = pose_error(robot, s, T)
            if ep > 1e-8 * scale or er > 1e-8:
                problems.append(
                    f"a solution misses the pose by {max(ep, er):.2e} at q = {np.round(q, 6).tolist()}"
                )
                break
        # a member of an infinite family matches on its fixed joints (the free ones are a choice)
        listed = any(same_configuration(robot, s, q, free=result.free_joints) for s in solutions)
        if listed or (numeric and solutions):
            recovered += 1
    if not problems and recovered < tried - 1:  # a sample may land on a singular pose
        what = "a solution was found" if numeric else "the sampled configuration was recovered"
        problems.append(f"{what} in {recovered} of {tried} poses")
    if not problems and tried < samples // 2:
        problems.append(
            f"only {tried} of {samples} sampled configurations could be put on the task's constraints"
        )
    return problems


def write_files(files: dict[str, str], out_dir: str | os.PathLike) -> list[Path]:
    """Write every file or none, and leave no temporary behind.

    Each file goes to a temporary name beside its target first; then each target that exists is kept
    as a backup (a hard link, else a copy) and the temporaries are renamed over the targets. On any
    failure the temporaries are removed and the backups put back, so the old files stand untouched.
    """
    out = Path(out_dir)
    for name in files:
        target = out / name
        if Path(name).name != name:
            raise ValueError(f"{name}: not a plain file name")
        if target.is_symlink() or (target.exists() and not target.is_file()):
            raise IsADirectoryError(f"{target}: exists and is not a regular file; nothing was written")
    out.mkdir(parents=True, exist_ok=True)
    staged: list[tuple[Path, Path]] = []  # (temporary, target)
    backups: dict[Path, Path] = {}  # target -> its old file
    replaced: list[Path] = []
    try:
        for name, text in files.items():
            fd, tmp = tempfile.mkstemp(dir=out, prefix=f".{name}.", suffix=".tmp")
            staged.append((Path(tmp), out / name))
            with os.fdopen(fd, "w", encoding="utf-8", newline="\n") as fh:
                fh.write(text)
            os.chmod(tmp, 0o666 & ~_umask())  # mkstemp makes files private; generated code is not
        for _, target in staged:
            if target.exists():
                backups[target] = _backup(target)
        for tmp, target in staged:
            os.replace(tmp, target)
            replaced.append(target)
    except BaseException:
        for tmp, _ in staged:
            tmp.unlink(missing_ok=True)
        for target in replaced:
            if target in backups:
                os.replace(backups.pop(target), target)
            else:
                target.unlink(missing_ok=True)
        raise
    finally:
        for backup in backups.values():
            backup.unlink(missing_ok=True)
    return [target for _, target in staged]


def _umask() -> int:
    umask = os.umask(0)
    os.umask(umask)
    return umask


def _backup(target: Path) -> Path:
    """A second name for the current file at ``target`` (it survives the rename over ``target``)."""
    fd, name = tempfile.mkstemp(dir=target.parent, prefix=f".{target.name}.", suffix=".bak")
    os.close(fd)
    backup = Path(name)
    try:
        backup.unlink()
        os.link(target, backup)
    except OSError:
        shutil.copy2(target, backup)
    return backup
