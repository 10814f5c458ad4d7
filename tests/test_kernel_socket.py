"""The course's kernel websocket (projlib.course.kernel_socket): selected by every server profile
of the course, and a kernel's small replies reach a websocket client at once."""
import json
import os
import sys
from pathlib import Path

import pytest

from projlib.course.kernel_socket import CLASS_NAME, NoDelayKernelWebsocketConnection

ROOT = Path(__file__).resolve().parents[1]


def test_every_course_profile_selects_the_socket():
    student = json.loads((ROOT / "jupyter/student/jupyter_server_config.json").read_text())
    present = json.loads((ROOT / "jupyter/present/voila.json").read_text())
    assert student["ServerApp"]["kernel_websocket_connection_class"] == CLASS_NAME
    assert present["Voila"]["kernel_websocket_connection_class"] == CLASS_NAME
    assert f"--ServerApp.kernel_websocket_connection_class={CLASS_NAME}" in (
        ROOT / "Makefile").read_text()          # make lab-instructor
    post = (ROOT / "binder/postBuild").read_text()
    assert "jupyter/student/jupyter_server_config.json" in post
    assert "kernel_websocket_connection_class" in post


def test_the_servers_accept_the_setting():
    from jupyter_server.serverapp import ServerApp
    from traitlets.config import Config
    from voila.app import Voila
    for app, section in ((ServerApp, "ServerApp"), (Voila, "Voila")):
        config = Config({section: {"kernel_websocket_connection_class": CLASS_NAME}})
        assert app(config=config).kernel_websocket_connection_class is \
            NoDelayKernelWebsocketConnection


@pytest.fixture(scope="module")
def bench():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        import kernel_socket_bench
    finally:
        sys.path.remove(str(ROOT / "benchmarks"))
    return kernel_socket_bench


def test_a_kernels_small_replies_reach_the_websocket_at_once(bench, monkeypatch):
    """A value sent while the kernel works: its echo reaches the websocket client within a few
    ms of the kernel sending it (jupyter-server's own socket holds it for the client's delayed
    ACK, 40 ms or more on Linux; benchmarks/kernel_socket_bench.py prints both)."""
    monkeypatch.setenv("PATH", os.path.dirname(sys.executable) + os.pathsep + os.environ["PATH"])
    out = bench.measure(CLASS_NAME, trials=4)
    held = out[("websocket", "echo_update")] - out[("kernel", "echo_update")]
    assert held < 20.0, f"the echo reached the websocket {held:.1f} ms after the kernel sent it"
