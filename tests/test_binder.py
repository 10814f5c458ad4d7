"""The hosted environment (binder/) installs what pyproject.toml declares."""
import importlib.util
import json
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def _generator():
    path = ROOT / "binder" / "requirements_from_pyproject.py"
    spec = importlib.util.spec_from_file_location("requirements_from_pyproject", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_binder_requirements_are_pyprojects_dependencies_and_the_present_extra():
    gen = _generator()
    assert (ROOT / "binder" / "requirements.txt").read_text() == gen.text(), (
        "binder/requirements.txt is stale: run python binder/requirements_from_pyproject.py")
    assert any(r.startswith("voila") for r in gen.requirements())
    assert any(r.startswith("jupyterlab") for r in gen.requirements())


def test_binder_post_build_installs_projlib_and_the_course_settings():
    post = (ROOT / "binder" / "postBuild").read_text()
    assert "pip install --no-deps ." in post and "jupyter/overrides.json" in post
    assert (ROOT / "binder" / "postBuild").stat().st_mode & 0o111


def test_course_settings_turn_off_the_news_and_open_markdown_rendered():
    settings = json.loads((ROOT / "jupyter" / "overrides.json").read_text())
    notes = settings["@jupyterlab/apputils-extension:notification"]
    assert notes == {"checkForUpdates": False, "fetchNews": "false"}
    viewers = settings["@jupyterlab/docmanager-extension:plugin"]["defaultViewers"]
    assert viewers["markdown"] == "Markdown Preview"


def test_binder_post_build_leaves_the_answer_keys_out_of_the_students_tree():
    post = (ROOT / "binder" / "postBuild").read_text()
    assert "rm -rf exercises/source exercises/README.md" in post
    assert post.index("pip install --no-deps .") < post.index("rm -rf exercises/source")
