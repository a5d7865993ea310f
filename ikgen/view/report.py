"""The derivation as a report (``ikgen explain --html``): one self-contained HTML page with the
joints, the axis relations, the counting rule, the decomposition chosen and every closed form as
an equation, typeset as MathML (which browsers render without a script), and a figure of the robot
at q = 0 with its axes. ``to_pdf`` prints the page with a headless Chromium where one is installed.
"""

from __future__ import annotations

import io
import math
import shutil
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path
from typing import BinaryIO

import numpy as np
import sympy as sp
from markupsafe import Markup
from sympy.printing.mathml import MathMLPresentationPrinter

from ..analysis import JOINT_COLUMNS, axis_relations, degeneracy, joint_table
from ..codegen.templates import html_environment
from ..families import NoDecomposition, choose_decomposition
from ..model import Robot
from ..snap import snap_axes
from ..version import __version__
from .figures import plt, robot_3d, save

BROWSERS = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")


class NoConverter(RuntimeError):
    """No program that prints HTML to PDF is installed."""


@dataclass(frozen=True)
class Step:
    title: str
    equations: list[Markup]
    note: str


def explain_page(robot: Robot, plan, tol: float) -> str:
    """The report of ``robot`` and its derived ``plan`` (module docstring)."""
    ideal, moves = snap_axes(robot, tol)
    try:
        decomposition = choose_decomposition(ideal, tol)
        summary, refusal = decomposition.summary, ""
    except NoDecomposition as exc:
        summary, refusal = [], str(exc)
    steps = [Step(s.title, [mathml(eq) for eq in s.equations], s.note) for s in plan.derivation]
    env = html_environment()
    return env.get_template("view/report.html.j2").render(
        robot=robot,
        plan=plan,
        version=__version__,
        tol=tol,
        joints=joint_table(robot),
        joint_columns=JOINT_COLUMNS,
        relations=[
            (
                f"{r.i + 1}–{r.j + 1}",
                r.describe(),
                f"{math.degrees(r.angle):.6g}",
                "–" if r.distance is None else f"{r.distance:.6g}",
            )
            for r in axis_relations(robot, tol)
        ],
        counting=degeneracy(robot, tol).describe(),
        moves=[m.describe() for m in moves],
        summary=summary,
        refusal=refusal,
        steps=steps,
        figure=Markup(_figure_svg(robot)),
    )


class _Printer(MathMLPresentationPrinter):
    """sympy's presentation MathML with a matrix's brackets stretched to its height (MathML Core
    stretches an operator only when told) and atan2 under its own name."""

    def _print_MatrixBase(self, m):
        row = super()._print_MatrixBase(m)
        for fence in row.getElementsByTagName("mo")[:1] + row.getElementsByTagName("mo")[-1:]:
            fence.setAttribute("stretchy", "true")
        return row

    def _print_atan2(self, e):
        row = self.dom.createElement("mrow")
        name = self.dom.createElement("mi")
        name.appendChild(self.dom.createTextNode("atan2"))
        row.appendChild(name)
        row.appendChild(self._print(sp.Tuple(*e.args)))
        return row


def mathml(expr) -> Markup:
    """A sympy expression or equation as a MathML block (presentation markup)."""
    body = _Printer({"mat_delim": "["}).doprint(expr)
    return Markup('<math display="block">') + Markup(body) + Markup("</math>")


def _figure_svg(robot: Robot) -> str:
    """The robot at q = 0, its axes numbered, as inline SVG (its XML prologue dropped)."""
    figure = robot_3d(robot, [np.zeros(robot.dof)], title=f"{robot.name} at q = 0")
    buffer = io.BytesIO()
    with plt.rc_context({"svg.fonttype": "none"}):  # text as text, not paths: smaller, searchable
        save(figure, buffer, "svg")
    text = buffer.getvalue().decode("utf-8")
    return text[text.index("<svg") :]


def find_browser() -> str | None:
    """A Chromium-family browser on PATH, or None."""
    return next((path for name in BROWSERS if (path := shutil.which(name))), None)


def to_pdf(html: str, output: BinaryIO, timeout: float = 120.0) -> None:
    """Print ``html`` as PDF into the binary file ``output`` with a headless Chromium."""
    browser = find_browser()
    if browser is None:
        raise NoConverter("no HTML-to-PDF converter found: install chromium (apt-get install chromium)")
    with tempfile.TemporaryDirectory(prefix="ikgen-pdf-") as folder:
        page, pdf = Path(folder) / "report.html", Path(folder) / "report.pdf"
        page.write_text(html, encoding="utf-8")
        command = [
            browser,
            "--headless",
            "--no-sandbox",
            "--disable-gpu",
            "--no-first-run",
            "--disable-background-networking",
            "--disable-component-update",
            "--disable-sync",
            f"--user-data-dir={Path(folder) / 'profile'}",
            "--no-pdf-header-footer",
            f"--print-to-pdf={pdf}",
            page.as_uri(),
        ]
        try:
            done = subprocess.run(command, capture_output=True, text=True, timeout=timeout)
        except subprocess.TimeoutExpired:
            raise NoConverter(f"{Path(browser).name} did not print the PDF in {timeout:g} s") from None
        if done.returncode != 0 or not pdf.is_file() or not pdf.read_bytes().startswith(b"%PDF"):
            last = (done.stderr.strip().splitlines() or ["no output"])[-1]
            raise NoConverter(f"{Path(browser).name} did not print the PDF: {last}")
        output.write(pdf.read_bytes())
