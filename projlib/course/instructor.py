"""Release and grade the exercises with nbgrader (``python -m projlib exercises ...``).

Both commands run nbgrader itself in a scratch course directory, so an instructor
needs no nbgrader course of their own:

* ``release``: ``nbgrader generate_assignment`` on ``EXERCISES/source/NN_topic.ipynb``
  writes ``EXERCISES/student/NN_topic.ipynb`` (solutions replaced by
  ``raise NotImplementedError()``, hidden tests removed, outputs cleared).
* ``grade``: ``nbgrader autograde`` (with a time limit per cell) on the submitted
  notebooks, then one CSV row per student and exercise from nbgrader's gradebook,
  with the reason where points were lost.

EXERCISES is the course's ``exercises/`` folder (``source/`` and ``student/``), which is
not part of the installed package: ``--exercises DIR`` names it; without it,
:func:`find_exercises` takes ``./exercises`` (when it has ``source/``) or the checkout an
editable install imports projlib from, and otherwise asks for ``--exercises``.

nbgrader is imported only here, and only when a command runs.
"""
import csv
import importlib.util
import json
import os
import shutil
import subprocess
import sys
import tempfile
from dataclasses import dataclass
from pathlib import Path

from ..errors import ParameterError, ProjlibError

COURSE = "projlib"
CSV_FIELDS = ("student", "assignment", "exercise", "points", "max_points", "reason")


class NbgraderError(ProjlibError, RuntimeError):
    """nbgrader is missing or one of its commands failed."""


# ------------------------------------------------------------------------ exercises/
def _checkout_exercises():
    """``exercises/`` of the repository checkout this projlib is imported from, or None.

    An editable install (``pip install -e .``) imports the checkout's own files, so the
    package's grandparent folder is the repository; an ordinary install into site-packages
    has no ``pyproject.toml`` and no ``exercises/`` next to the package.
    """
    repo = Path(__file__).resolve().parents[2]      # projlib/course/instructor.py
    exercises = repo / "exercises"
    if (repo / "pyproject.toml").is_file() and (exercises / "source").is_dir():
        return exercises
    return None


def find_exercises(path=None):
    """The exercises folder (with ``source/`` and ``student/``).

    ``path`` if given; else ``exercises/`` in the current directory when it has ``source/``;
    else the ``exercises/`` of the repository an editable install runs from.  Raises
    ParameterError, naming ``--exercises``, when there is none (an installed package does
    not ship the exercises).
    """
    if path is not None:
        path = Path(path)
        if not (path / "source").is_dir():
            raise ParameterError(f"--exercises must be a folder with source/NN_topic.ipynb "
                                 f"notebooks, got {path} (no source/ in it)")
        return path
    here = Path.cwd() / "exercises"
    if (here / "source").is_dir():
        return here
    found = _checkout_exercises()
    if found is None:
        raise ParameterError(
            "no exercises folder found: pass --exercises DIR (the course's exercises/ folder, "
            "with source/ and student/); there is no exercises/source/ in the current directory "
            "and projlib is not an editable install of the repository")
    return found


# --------------------------------------------------------------------------- course
def _nbgrader_env():
    if importlib.util.find_spec("nbgrader") is None:
        raise NbgraderError("nbgrader is not installed: pip install -e '.[instructor]'")
    env = dict(os.environ)
    # nbgrader runs alembic as a subprocess: the interpreter's bin/ must be on PATH
    env["PATH"] = str(Path(sys.executable).parent) + os.pathsep + env.get("PATH", "")
    return env


def _batch(course, generate=(), autograde=(), timeout=30.0):
    """Run nbgrader in one subprocess (its imports take most of the time): generate the
    assignments ``generate``, then autograde each (assignment, student) of ``autograde``.

    Returns {"assignment/student": log} for every autograde that nbgrader reports failed.
    """
    job = {"root": str(course), "generate": list(generate),
           "autograde": [list(pair) for pair in autograde], "timeout": float(timeout)}
    job_file = Path(course) / "projlib_job.json"
    job_file.write_text(json.dumps(job), encoding="utf-8")
    cmd = [sys.executable, "-m", "projlib.course.instructor", str(job_file)]
    proc = subprocess.run(cmd, cwd=course, env=_nbgrader_env(), capture_output=True, text=True,
                          check=False)
    if proc.returncode != 0:
        raise NbgraderError(f"nbgrader failed (exit {proc.returncode}):\n"
                            + (proc.stderr or proc.stdout)[-3000:])
    return json.loads((Path(course) / "projlib_result.json").read_text(encoding="utf-8"))


def _run_job(job_file):
    """The subprocess side of :func:`_batch`: nbgrader's own API, in one process."""
    from nbgrader.apps import NbGraderAPI
    from nbgrader.coursedir import CourseDirectory
    from traitlets.config import Config

    job = json.loads(Path(job_file).read_text(encoding="utf-8"))
    root = Path(job["root"])
    config = Config()
    config.CourseDirectory.root = str(root)
    config.CourseDirectory.course_id = COURSE
    config.CourseDirectory.db_url = "sqlite:///" + str(root / "gradebook.db")
    config.ExecutePreprocessor.timeout = job["timeout"]
    config.ExecutePreprocessor.interrupt_on_timeout = True
    api = NbGraderAPI(CourseDirectory(config=config), config=config)
    for name in job["generate"]:
        result = api.generate_assignment(name, force=True, create=True)
        if not result["success"]:
            raise NbgraderError(f"nbgrader generate_assignment {name} failed:\n"
                                + result.get("error", "") + result.get("log", ""))
    failed = {}
    for name, student in job["autograde"]:
        # one failing notebook must not stop the others
        result = api.autograde(name, student, force=True, create=True)
        if not result["success"]:
            failed[f"{name}/{student}"] = (result.get("log", "") + "\n" + result.get("error", ""))[-6000:]
    (root / "projlib_result.json").write_text(json.dumps(failed), encoding="utf-8")


def _new_course(tmp):
    course = Path(tmp)
    (course / "source").mkdir()
    return course


def _add_source(course, source_nb):
    """Copy a source notebook into the course; returns its release path."""
    name = source_nb.stem
    dest = course / "source" / name
    dest.mkdir()
    shutil.copyfile(source_nb, dest / source_nb.name)
    return course / "release" / name / source_nb.name


def source_notebooks(source_dir=None):
    """The source notebooks NN_topic.ipynb (default: those of :func:`find_exercises`)."""
    if source_dir is None:
        source_dir = find_exercises() / "source"
    notebooks = sorted(Path(source_dir).glob("[0-9][0-9]_*.ipynb"))
    if not notebooks:
        raise ParameterError(f"source_dir must contain NN_topic.ipynb notebooks, got {source_dir}")
    return notebooks


# -------------------------------------------------------------------------- release
def release(source_dir=None, student_dir=None, names=None):
    """Write the student version of every source notebook (or of ``names``) with nbgrader.

    ``source_dir`` defaults to ``source/`` of :func:`find_exercises`, ``student_dir`` to the
    folder ``student/`` next to ``source_dir``.  Returns the list of written paths.
    Deterministic: the same sources give the same bytes.
    """
    if source_dir is None:
        source_dir = find_exercises() / "source"
    if student_dir is None:
        student_dir = Path(source_dir).parent / "student"
    notebooks = source_notebooks(source_dir)
    if names:
        unknown = set(names) - {nb.stem for nb in notebooks}
        if unknown:
            raise ParameterError(f"names must be exercise notebooks in {source_dir}, got "
                                 f"{sorted(unknown)}")
        notebooks = [nb for nb in notebooks if nb.stem in names]
    student_dir = Path(student_dir)
    student_dir.mkdir(parents=True, exist_ok=True)
    written = []
    with tempfile.TemporaryDirectory(prefix="projlib-release-") as tmp:
        course = _new_course(tmp)
        released = [_add_source(course, nb) for nb in notebooks]
        _batch(course, generate=[nb.stem for nb in notebooks])
        for nb, path in zip(notebooks, released):
            target = student_dir / nb.name
            shutil.copyfile(path, target)
            written.append(target)
    return written


# ---------------------------------------------------------------------------- grade
@dataclass(frozen=True)
class Submission:
    student: str
    assignment: str
    path: Path


def find_submissions(paths, known):
    """Submissions from files or directories.

    A file ``.../STUDENT/NN_topic.ipynb`` (or nbgrader's ``STUDENT/NN_topic/NN_topic.ipynb``)
    is STUDENT's submission of NN_topic; a directory stands for the notebooks inside it.
    """
    found = []
    for p in map(Path, paths):
        if p.is_dir():
            files = sorted(p.rglob("[0-9][0-9]_*.ipynb"))
            files = [f for f in files if ".ipynb_checkpoints" not in f.parts]
            if not files:
                raise ParameterError(f"submission directory {p} holds no NN_topic.ipynb notebook")
        elif p.is_file():
            files = [p]
        else:
            raise ParameterError(f"submission must be a notebook or a directory, got {p} "
                                 "(no such file)")
        for f in files:
            if f.stem not in known:
                raise ParameterError(f"submission {f} must be named like an exercise notebook "
                                     f"({', '.join(sorted(known))})")
            parent = f.resolve().parent
            student = parent.parent.name if parent.name == f.stem else parent.name
            found.append(Submission(student, f.stem, f))
    seen = set()
    for s in found:
        if (s.student, s.assignment) in seen:
            raise ParameterError(f"two submissions of {s.assignment} by student {s.student!r}")
        seen.add((s.student, s.assignment))
    return found


def _exercise_name(grade_id):
    """nbgrader grade_id ``ex02_3`` -> exercise ``02.3``."""
    return grade_id[2:].replace("_", ".") if grade_id.startswith("ex") else grade_id


def _reasons(notebook_path):
    """(grade_id -> why a graded cell failed, set of grade_ids present) from the autograded
    notebook: the check's hint (its line starting with ✗) or else the error."""
    reasons, present = {}, set()
    try:
        nb = json.loads(Path(notebook_path).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return reasons, present
    for cell in nb.get("cells", []):
        meta = cell.get("metadata", {}).get("nbgrader", {})
        if not meta.get("grade") or cell.get("cell_type") != "code":
            continue
        present.add(meta.get("grade_id"))
        hint, error = None, None
        for out in cell.get("outputs", []):
            if out.get("output_type") == "stream":
                for line in "".join(out.get("text", "")).splitlines():
                    if line.startswith("✗"):
                        hint = line[1:].strip()
            elif out.get("output_type") == "error":
                name, value = out.get("ename", "Error"), str(out.get("evalue", "")).strip()
                error = f"{name}: {value}" if value else name
        if hint or error:
            reasons[meta["grade_id"]] = hint or error
    return reasons, present


def _rows_from_gradebook(course, submissions, failed):
    from nbgrader.api import Gradebook, MissingEntry
    rows = []
    db_url = "sqlite:///" + str(course / "gradebook.db")
    with Gradebook(db_url) as gb:
        for s in submissions:
            autograded = course / "autograded" / s.student / s.assignment / f"{s.assignment}.ipynb"
            reasons, present = _reasons(autograded)
            try:
                nb = gb.find_submission_notebook(s.assignment, s.assignment, s.student)
                grades = {g.name: g for g in nb.grades}
            except MissingEntry:
                nb, grades = None, {}
            for cell in gb.find_notebook(s.assignment, s.assignment).grade_cells:
                g = grades.get(cell.name)
                score = float(g.score) if g is not None and nb is not None else 0.0
                if nb is None or not autograded.exists():
                    log = failed.get(f"{s.assignment}/{s.student}", "").strip().splitlines()
                    reason = ("not graded: nbgrader could not autograde this notebook"
                              + (f" ({log[-1].strip()})" if log else ""))
                else:
                    reason = reasons.get(cell.name, "")
                    if cell.name not in present:
                        reason = "the check cell was deleted from the notebook"
                    elif score < cell.max_score and not reason:
                        reason = "check failed"
                rows.append({"student": s.student, "assignment": s.assignment,
                             "exercise": _exercise_name(cell.name), "points": score,
                             "max_points": float(cell.max_score), "reason": reason})
    return rows


def grade(paths, csv_out=None, timeout=30, source_dir=None, keep=None):
    """Autograde submissions with nbgrader; return the rows (and write them as CSV).

    ``timeout`` is the limit per cell in seconds: a cell that runs longer is stopped
    and scores 0; the rest of the notebook and the other notebooks are still graded.
    ``keep``: a directory to keep the scratch nbgrader course in (for inspection).
    ``source_dir``: the answer keys (default: ``source/`` of :func:`find_exercises`).
    """
    if not (isinstance(timeout, (int, float)) and 0 < timeout <= 3600):
        raise ParameterError(f"timeout must be in (0, 3600] seconds, got {timeout!r}")
    known = {nb.stem: nb for nb in source_notebooks(source_dir)}
    submissions = find_submissions(paths, known)
    if not submissions:
        raise ParameterError("no submissions given")
    tmp = tempfile.mkdtemp(prefix="projlib-grade-") if keep is None else str(keep)
    try:
        if keep is not None:
            Path(tmp).mkdir(parents=True, exist_ok=False)
        course = _new_course(tmp)
        names = sorted({s.assignment for s in submissions})
        for name in names:
            _add_source(course, known[name])
        for s in submissions:
            dest = course / "submitted" / s.student / s.assignment
            dest.mkdir(parents=True)
            shutil.copyfile(s.path, dest / f"{s.assignment}.ipynb")
        failed = _batch(course, generate=names, timeout=timeout,
                        autograde=[(s.assignment, s.student) for s in submissions])
        rows = _rows_from_gradebook(course, submissions, failed)
    finally:
        if keep is None:
            shutil.rmtree(tmp, ignore_errors=True)
    if csv_out is not None:
        with open(csv_out, "w", newline="", encoding="utf-8") as f:
            writer = csv.DictWriter(f, fieldnames=CSV_FIELDS)
            writer.writeheader()
            writer.writerows(rows)
    return rows


def summary(rows):
    """Total points per (student, assignment): {(student, assignment): (points, max)}."""
    totals = {}
    for r in rows:
        key = (r["student"], r["assignment"])
        p, m = totals.get(key, (0.0, 0.0))
        totals[key] = (p + r["points"], m + r["max_points"])
    return totals


# ------------------------------------------------------------------------- command line
_EXERCISES_HELP = ("the course's exercises folder, with source/ and student/ (default: "
                   "./exercises, else the repository of an editable install)")


def add_parser(sub):
    """Add ``exercises {release,grade}`` to the projlib command line."""
    ex = sub.add_parser(
        "exercises", help="release or grade the exercise notebooks (nbgrader underneath)",
        description="Instructor tools: release the student notebooks from EXERCISES/source/, "
                    "or autograde submissions with nbgrader in a scratch course directory. "
                    "EXERCISES is the course's exercises/ folder (--exercises DIR); it is not "
                    "part of an installed projlib.")
    # the sub-commands are parsers of the same class as `ex` (argparse's default)
    exsub = ex.add_subparsers(dest="action", metavar="ACTION")
    exsub.required = True
    rel = exsub.add_parser("release", help="write EXERCISES/student/ from EXERCISES/source/")
    rel.add_argument("names", nargs="*", metavar="NN_topic",
                     help="only these notebooks (default: all)")
    rel.add_argument("--exercises", default=None, metavar="DIR", help=_EXERCISES_HELP)
    rel.add_argument("--source", default=None, metavar="DIR",
                     help="source notebooks (default: EXERCISES/source)")
    rel.add_argument("--out", default=None, metavar="DIR",
                     help="where to write the student notebooks (default: EXERCISES/student)")
    gr = exsub.add_parser(
        "grade", help="autograde submitted notebooks and write one CSV row per exercise",
        description="Each SUBMISSION is a notebook STUDENT/NN_topic.ipynb (the student id is the "
                    "name of its folder) or a folder of such notebooks.")
    gr.add_argument("submissions", nargs="+", metavar="SUBMISSION")
    gr.add_argument("--csv", required=True, metavar="OUT", help="CSV file to write")
    gr.add_argument("--timeout", type=float, default=30.0, metavar="S",
                    help="time limit per cell in seconds (default 30)")
    gr.add_argument("--exercises", default=None, metavar="DIR", help=_EXERCISES_HELP)
    gr.add_argument("--source", default=None, metavar="DIR",
                    help="source notebooks with the answer key (default: EXERCISES/source)")
    gr.add_argument("--keep", default=None, metavar="DIR",
                    help="keep nbgrader's course directory (gradebook, autograded notebooks) here")
    return ex


def run(args):
    """Execute a parsed ``exercises`` command; returns the exit code."""
    source = args.source
    if source is None:
        source = find_exercises(args.exercises) / "source"
    if args.action == "release":
        out = args.out
        if out is None:        # EXERCISES/student, or student/ next to --source
            out = (Path(args.exercises) if args.exercises else Path(source).parent) / "student"
        for path in release(source, out, names=args.names or None):
            print(path)
        return 0
    rows = grade(args.submissions, args.csv, timeout=args.timeout, source_dir=source,
                 keep=args.keep)
    for (student, assignment), (points, top) in sorted(summary(rows).items()):
        print(f"{student:20s} {assignment:18s} {points:g}/{top:g}")
    print(f"wrote {len(rows)} rows to {args.csv}")
    return 0


if __name__ == "__main__":          # the nbgrader subprocess of _batch
    _run_job(sys.argv[1])
