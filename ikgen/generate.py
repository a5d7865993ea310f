"""Spec in, solver out: derivation, rendering, a self-check, and an all-or-nothing write."""

from __future__ import annotations

import os
import pickle
import shutil
import tempfile
import types
from collections import OrderedDict
from dataclasses import dataclass
from pathlib import Path

from .analysis import DEFAULT_TOL
from .backends import BACKENDS
from .backends.python import load_module, render_python
from .check import fail_on, self_check
from .derive import derive
from .errors import LANGUAGES
from .model import Robot
from .plan import SolutionPlan


@dataclass
class Generated:
    """A derived solver: its plan and rendered files; ``module`` is the Python solver, loaded (rendered
    on first use when the build did not need it: a C build without the self-check)."""

    plan: SolutionPlan
    files: dict[str, str]  # file name -> source text
    _module: types.ModuleType | None = None

    @property
    def module(self) -> types.ModuleType:
        if self._module is None:
            self._module = load_module(render_python(self.plan), f"{self.plan.name}_ik")
        return self._module


def build(
    robot: Robot, lang: str = "python", tol: float = DEFAULT_TOL, check: bool = True, method: str = "auto"
) -> Generated:
    """Derive and render the solver of ``robot``; with ``check``, verify it before returning.

    ``method``: "auto" (a closed form where one fits, else numeric), "analytic" or "numeric".
    Under "auto" a closed form that fails its self-check gives way to the numeric solver, whose
    derivation says why (``plan.derivation[0]``); only a numeric solver that fails too is an error.
    The self-check runs on the Python solver (the derivation's check); a C build renders only C
    unless it is checked (the compiled solver's own check is ``native.check_c``).
    """
    if lang not in LANGUAGES:
        raise ValueError(f"--lang: unknown language {lang!r}; choose from {', '.join(LANGUAGES)}")
    plan = derived(robot, tol, method)
    source = module = None
    if check or lang == "python":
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
        fail_on(robot, problems)
    files = {f"{robot.name}_ik.py": source} if lang == "python" else BACKENDS[lang].render(plan)
    return Generated(plan, files, module)


PLANS_KEPT = 16  # derivations remembered, each a plan of sympy expressions
_plans: OrderedDict[bytes, SolutionPlan] = OrderedDict()


def derived(robot: Robot, tol: float = DEFAULT_TOL, method: str = "auto") -> SolutionPlan:
    """``derive(robot, tol, method)``, remembered for the last PLANS_KEPT robots: building one robot's
    Python and then its C solver, or compiling what was just generated, derives it once. The key is the
    robot's pickled content, so an equal robot hits and a changed one does not. Nothing changes a plan
    once derived (printers and checks only read it)."""
    try:
        key = pickle.dumps((robot, float(tol), method))
    except (pickle.PicklingError, TypeError, AttributeError):
        return derive(robot, tol, method)
    if key in _plans:
        _plans.move_to_end(key)
        return _plans[key]
    plan = _plans[key] = derive(robot, tol, method)
    while len(_plans) > PLANS_KEPT:
        _plans.popitem(last=False)
    return plan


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
