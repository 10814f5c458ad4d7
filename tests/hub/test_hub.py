"""A class on the real hub, end to end (issue 33, items 1 and 7).

An instructor and six students, all system users; the instructor's hub account (an admin)
creates the students and starts their servers through the hub's REST API; each student works
through their own server's REST API with their own token: nbgrader's Assignments-tab requests
(``POST /user/NAME/assignments/{fetch,submit,fetch_feedback}``, the handlers of nbgrader's
``assignment_list`` server extension) and the contents API (their notebook).  The instructor's
steps run as root (hub/course.py: nbgrader's release_assignment, collect and release_feedback;
the sandboxed grader in between), as the docs say grading must run: on the hub machine or a
grading machine, never in a student's server.

nbgrader's documented rules this checks (nbgrader docs, "Exchanging assignment files"): the
exchange's root must be writable by everyone; a submission is collected from
``inbound/{student_id}+{assignment_id}+{timestamp}``; released feedback lies in the exchange's
``feedback/`` under a hash of the submission's secret, so that "students can only access their
own feedback".  nbgrader's collect only warns when a submission's folder is not owned by the
student it names; hub/course.py collect sets it aside (tested with a forgery below).

The tests run in order and share the class (``CLASS``); each later one needs the earlier.
"""
import copy
import importlib.util
import json
import os
import re
from pathlib import Path

import pytest

from .conftest import PASSWORD, ROOT, STUDENTS, run_course
from .hubclient import HubError, Server, request, wait_for

pytestmark = pytest.mark.hub

ASSIGNMENT = "01_vacuum_exercises"
NOTEBOOK = f"{ASSIGNMENT}/{ASSIGNMENT}.ipynb"
#: alice, bob, carol, dave answer honestly; erin hands in the blank notebook; mallory copies
#: the answers computed at alice's numbers (and forges a submission in alice's name)
HONEST, BLANK, COPIER = STUDENTS[:4], "erin", "mallory"
CLASS = {}


def _key_solutions():
    key = json.loads((ROOT / "exercises/source" / f"{ASSIGNMENT}.ipynb").read_text())
    out = {}
    for cell in key["cells"]:
        meta = cell["metadata"].get("nbgrader", {})
        if meta.get("solution") and cell["cell_type"] == "code":
            lines = "".join(cell["source"]).splitlines()
            out[meta["grade_id"]] = "\n".join(ln for ln in lines if "### " not in ln) + "\n"
    return out


def numbers_of(student):
    """Another student's numbers, as a classmate would copy them (typed in as numbers: on
    the hub, ``variant`` takes the login, whatever ID it is given)."""
    from projlib.course.checks import variant
    saved = os.environ.pop("JUPYTERHUB_USER", None)
    try:
        theirs = variant("01", student)
    finally:
        if saved is not None:
            os.environ["JUPYTERHUB_USER"] = saved
    return {"zeta": theirs.zeta, "angle_deg": theirs.angle_deg}


def answered(nb, numbers=None):
    """The student's notebook with the key's code in every solution cell: computed at the
    student's own numbers (``my``), or with ``numbers`` (another's) written in."""
    nb = copy.deepcopy(nb)
    solutions = _key_solutions()
    for cell in nb["cells"]:
        grade_id = cell["metadata"].get("nbgrader", {}).get("grade_id")
        if grade_id in solutions:
            code = solutions[grade_id]
            for name, value in (numbers or {}).items():
                code = code.replace(f"my.{name}", repr(value))
            cell["source"] = code
    return nb


def _server(name):
    return CLASS["servers"][name]


def test_instructor_creates_the_class_through_the_rest_api(hub):
    """The admin service's token makes the instructor's token (the instructor is a hub admin
    by the config); the instructor's token creates the students, starts every server and makes
    each student's token."""
    api, names = hub["hub"], hub["names"]
    teacher = names["teach"]
    teacher_token = api.create_token(teacher, "the instructor")
    assert api.api("/user", token=teacher_token)["admin"] is True
    students = [names[s] for s in STUDENTS]
    created = api.api("/users", "POST", {"usernames": students}, token=teacher_token)
    assert sorted(u["name"] for u in created) == sorted(students)
    for name in students:
        api.api(f"/users/{name}/server", "POST", {}, token=teacher_token)
    for name in students:
        wait_for(f"{name}'s server", lambda n=name: api.server_ready(n), timeout=180)
    CLASS["servers"] = {s: Server(hub["url"], names[s], api.api(
        f"/users/{names[s]}/tokens", "POST", {"note": "student", "expires_in": 3600},
        token=teacher_token)["token"]) for s in STUDENTS}
    who = _server("alice").call("/api/me")
    assert who["identity"]["name"] == names["alice"]
    lessons = {f["name"] for f in _server("alice").contents("lessons")["content"]}
    assert "01_vacuum.ipynb" in lessons           # her own copy, made at her first start


def test_release_and_fetch(hub):
    """The instructor releases (nbgrader release_assignment); every student fetches it from
    their Assignments tab's request into their own home, in their own server."""
    assert ASSIGNMENT in run_course(hub["state"], "release", ASSIGNMENT)
    for s in STUDENTS:
        listing = _server(s).assignments("fetch", ASSIGNMENT)
        fetched = [a for a in listing["value"] if a["assignment_id"] == ASSIGNMENT]
        assert fetched and fetched[0]["status"] == "fetched", listing
        nb = _server(s).contents(NOTEBOOK)["content"]
        assert any("raise NotImplementedError()" in "".join(c["source"]) for c in nb["cells"])
    CLASS["released"] = _server("alice").contents(NOTEBOOK)["content"]


def test_each_student_gets_their_own_numbers_from_their_hub_login(hub):
    """No ID typed: the setup cell's variant comes from JUPYTERHUB_USER, the hub login."""
    seen = {}
    for s in ("alice", "bob"):
        out, err = _server(s).execute(
            "import os\nfrom projlib.course.checks import variant\n"
            "print(os.environ['JUPYTERHUB_USER'], variant('01').zeta)")
        assert not err, err
        user, zeta = out.split()
        assert user == hub["names"][s]
        seen[s] = float(zeta)
    assert seen["alice"] != seen["bob"]


def test_the_key_is_out_of_a_students_reach(hub):
    """A student's kernel has no instructor's package and cannot read the checkout's answer
    key (hub/course.py setup locks it), nor the instructor's nbgrader course."""
    key = ROOT / "exercises/source" / f"{ASSIGNMENT}.ipynb"
    out, err = _server("bob").execute(
        "import importlib.util\nprint(importlib.util.find_spec('projlib_instructor'))\n"
        f"for p in ({str(key)!r}, {str(hub['state'] / 'course/source')!r}):\n"
        "    try:\n"
        "        open(p).read() if p.endswith('.ipynb') else __import__('os').listdir(p)\n"
        "        print('read', p)\n"
        "    except PermissionError:\n        print('refused')\n")
    assert out.split() == ["None", "refused", "refused"], (out, err)


@pytest.mark.skipif(importlib.util.find_spec("projlib_instructor.checks_service") is None,
                    reason="projlib_instructor.checks_service (the hub's check service, "
                           "branch `service`) is not installed: no graded check to ask")
def test_a_graded_check_is_answered_by_the_service(hub):
    """A logged-in student's check() of a graded exercise goes to the hub's service (the key
    stays with it): a right answer at their numbers gets ✓, and after the attempt limit
    (PROJLIB_CHECKS_ATTEMPTS=3 here) the service refuses."""
    setup = "".join(next(c["source"] for c in CLASS["released"]["cells"]
                         if c["metadata"].get("nbgrader", {}).get("grade_id") == "setup"))
    right = _key_solutions()["ex01_3_solution"]
    out, err = _server("carol").execute(
        "import os\n" + setup + "\n" + right + "\nprint(os.environ['PROJLIB_CHECKS_URL'])\n"
        "check('01.3', name='zeta_target')\n")
    assert not err, err
    assert "✓" in out, out
    answers = []
    for _ in range(4):       # 0.0 lands level (45°): in 01.3's form, wrong for every target
        out, _err = _server("dave").execute(
            setup + "\nzeta_target = 0.0\ncheck('01.3', name='zeta_target')")
        answers.append(out)
    assert "✓" not in "".join(answers)
    assert "attempt 1 of 3" in answers[0], answers[0]
    assert "no attempts left for 01.3 (3 of 3 used)" in answers[-1], answers[-1]


def test_students_answer_and_submit(hub):
    """Honest students put the key's code (at their own numbers) in their notebook, erin
    leaves it blank, mallory computes at alice's numbers; each submits from their server."""
    released = CLASS["released"]
    for s in HONEST:
        _server(s).put_notebook(NOTEBOOK, answered(released))
    _server(COPIER).put_notebook(NOTEBOOK, answered(released, numbers_of(hub["names"]["alice"])))
    for s in STUDENTS:
        listing = _server(s).assignments("submit", ASSIGNMENT)
        mine = [a for a in listing["value"] if a["assignment_id"] == ASSIGNMENT
                and a["status"] == "submitted"]
        assert mine, listing


def test_a_forged_submission_is_set_aside_at_collect(hub):
    """mallory's kernel writes a newer blank submission into the exchange in alice's name
    (the inbound folder is writable by all, as nbgrader needs): collect sets it aside, and
    every student's own submission is collected under their name."""
    alice = hub["names"]["alice"]
    inbound = hub["state"] / "exchange/projlib/inbound"
    forged = f"{alice}+{ASSIGNMENT}+2999-01-01 00:00:00.000000 UTC+forged"
    blank = json.dumps(CLASS["released"])
    out, err = _server(COPIER).execute(
        f"import os\np = {str(inbound / forged)!r}\nos.mkdir(p)\n"
        f"open(os.path.join(p, {ASSIGNMENT + '.ipynb'!r}), 'w').write({blank!r})\n"
        f"open(os.path.join(p, 'timestamp.txt'), 'w').write('2999-01-01 00:00:00.000000 UTC')\n"
        "print('forged')")
    assert out.strip() == "forged", err
    log = run_course(hub["state"], "collect", ASSIGNMENT)
    assert f"set aside {forged}" in log and hub["names"][COPIER] in log, log
    submitted = hub["state"] / "course/submitted"
    assert sorted(p.name for p in submitted.iterdir()) == sorted(hub["names"][s] for s in STUDENTS)
    assert (os.stat(hub["state"] / "exchange").st_mode & 0o7777) == 0o1777
    stamp = (submitted / alice / ASSIGNMENT / "timestamp.txt").read_text()
    assert not stamp.startswith("2999"), stamp


def _automatic_points(csv_path):
    import csv
    totals = {}
    with open(csv_path, newline="", encoding="utf-8") as f:
        for row in csv.DictReader(f):
            if not row["exercise"].endswith(" why"):
                got, top = totals.get(row["student"], (0.0, 0.0))
                totals[row["student"]] = (got + float(row["points"]),
                                          top + float(row["max_points"]))
    return totals


def test_grading_each_at_their_own_numbers(hub):
    """The sandboxed grader on nbgrader's submitted/ tree: the honest students get every
    automatic point at their own numbers, the blank notebook none, and the copy of alice's
    numbers loses the exercises whose answers are numbers (not the functions)."""
    log = run_course(hub["state"], "grade", "--seed", "1", "--jobs", "2")
    assert "6 feedback pages" in log, log
    totals = _automatic_points(hub["state"] / "grades/grades.csv")
    names = hub["names"]
    assert set(totals) == {names[s] for s in STUDENTS}
    for s in HONEST:
        got, top = totals[names[s]]
        assert got == top > 0, (s, got, top)
    assert totals[names[BLANK]][0] == 0
    got, top = totals[names[COPIER]]
    assert 0 < got < top, (got, top)
    CLASS["totals"] = totals


def test_feedback_released_and_each_fetches_only_their_own(hub):
    """nbgrader's release_feedback, then every student's fetch_feedback: their own page (their
    name, their points), nobody else's; another student's home and the exchange's feedback
    folder cannot be listed from a student's kernel."""
    run_course(hub["state"], "release-feedback", ASSIGNMENT)
    names = hub["names"]
    for s in STUDENTS:
        _server(s).assignments("fetch_feedback", ASSIGNMENT)
        folder = _server(s).contents(f"{ASSIGNMENT}/feedback")["content"]
        assert len(folder) == 1, folder            # one submission, one timestamp folder
        page = _server(s).contents(f"{folder[0]['path']}/{ASSIGNMENT}.html")["content"]
        assert names[s] in page
        others = [names[o] for o in STUDENTS if o != s]
        assert not [o for o in others if o in page], s
    out, err = _server(COPIER).execute(
        "import os\nfor p in (" + repr(str(hub["state"] / "exchange/projlib/feedback"))
        + ", os.path.expanduser('~" + names["alice"] + "')):\n"
        "    try:\n        os.listdir(p); print('listed', p)\n"
        "    except PermissionError:\n        print('refused')\n")
    assert out.split() == ["refused", "refused"], (out, err)


def test_a_student_logs_in_through_the_hub_page_in_chromium(hub, browser_context):
    """alice logs in on the hub's login page (the test's password login), opens her fetched
    assignment in JupyterLab, and her browser session (the login's cookie) sees it submitted
    in nbgrader's Assignments list."""
    page = browser_context.new_page()
    name = hub["names"]["alice"]
    page.goto(f"{hub['url']}/hub/login", wait_until="domcontentloaded")
    page.fill("input[name=username]", name)
    page.fill("input[name=password]", PASSWORD)
    page.click("input[type=submit], button[type=submit]")
    page.wait_for_url(re.compile(f"/user/{name}/"), timeout=60_000)
    page.goto(f"{hub['url']}/user/{name}/lab/tree/{NOTEBOOK}", wait_until="domcontentloaded")
    page.wait_for_selector(".jp-Notebook .jp-Cell", timeout=90_000)
    assert "Exercises 01" in page.inner_text(".jp-Notebook")
    page.screenshot(path=str(_shots() / "hub-alice-assignment.png"))
    news = page.goto(f"{hub['url']}/user/{name}/lab/api/settings/"
                     "@jupyterlab/apputils-extension:notification")
    schema = json.loads(news.text())["schema"]["properties"]          # the course's overrides
    assert schema["fetchNews"]["default"] == "false"                     # no news pop-up
    answer = page.goto(f"{hub['url']}/user/{name}/assignments?course_id=projlib")
    listing = json.loads(answer.text())
    mine = {a["status"] for a in listing["value"] if a["assignment_id"] == ASSIGNMENT}
    assert "submitted" in mine, listing
    page.close()


def test_a_students_token_cannot_create_users(hub):
    """A student's token cannot create hub users (403) nor read another's server."""
    bob = _server("bob")
    with pytest.raises(HubError, match="403"):
        request(f"{hub['url']}/hub/api/users/plstu-intruder", bob.token, "POST", {})
    alice = Server(hub["url"], hub["names"]["alice"], bob.token)
    with pytest.raises(HubError, match="403|404"):
        alice.contents(NOTEBOOK)


def _shots():
    """What the student saw, for a person to look at: $PROJLIB_SCREENSHOTS (as the browser
    suite) or a new folder in the temporary directory, printed."""
    import tempfile
    out = Path(os.environ.get("PROJLIB_SCREENSHOTS") or tempfile.mkdtemp(prefix="projlib-shots-"))
    out.mkdir(parents=True, exist_ok=True)
    print(f"hub screenshots: {out}")
    return out


@pytest.fixture(scope="module")
def browser_context():
    from browser.conftest import chromium, require_browser
    require_browser("hub suite")
    with chromium("projlib-hub-chromium-") as ctx:
        yield ctx
