"""The viewer's server listens on 127.0.0.1 only, and is shut down by close()."""

from __future__ import annotations

import socket
import subprocess
import urllib.request

import pytest

from armposture.viz import ArmViewer

from ._models import arm_or_model


def non_loopback_ipv4() -> str | None:
    """An IPv4 address of this machine that is not on the loopback interface, or None."""
    candidates = []
    with socket.socket(socket.AF_INET, socket.SOCK_DGRAM) as s:
        try:
            s.connect(("192.0.2.1", 9))  # TEST-NET-1; a UDP connect sends nothing
            candidates.append(s.getsockname()[0])
        except OSError:
            pass
    try:
        out = subprocess.run(["ip", "-4", "-o", "addr", "show"], capture_output=True,
                             text=True, timeout=10).stdout
        candidates += [line.split()[3].split("/")[0] for line in out.splitlines()
                       if len(line.split()) > 3]
    except (OSError, subprocess.SubprocessError):
        pass
    for address in candidates:
        if not address.startswith("127.") and address != "0.0.0.0":
            return address
    return None


def _connects(host: str, port: int) -> bool:
    try:
        with socket.create_connection((host, port), timeout=2):
            return True
    except OSError:
        return False


@pytest.fixture()
def live_viewer():
    viewer = ArmViewer(arm_or_model())
    try:
        yield viewer
    finally:
        viewer.close()


def test_url_is_loopback_and_serves_the_page(live_viewer):
    assert live_viewer.url.startswith("http://127.0.0.1:")
    with urllib.request.urlopen(live_viewer.url, timeout=5) as response:
        assert b"MeshCat.Viewer" in response.read()
    assert live_viewer._server.zmq_url.startswith("tcp://127.0.0.1:")


def test_viewer_cannot_be_reached_on_a_non_loopback_address(live_viewer):
    address = non_loopback_ipv4()
    if address is None:
        pytest.skip("this machine has no non-loopback IPv4 address to test against")
    web_port = live_viewer.server_port
    zmq_port = int(live_viewer._server.zmq_url.rsplit(":", 1)[1])
    # reachable on loopback ...
    assert _connects("127.0.0.1", web_port)
    assert _connects("127.0.0.1", zmq_port)
    # ... and not on the machine's other address (meshcat's own server would accept here)
    assert not _connects(address, web_port), f"viewer web port reachable on {address}"
    assert not _connects(address, zmq_port), f"viewer zmq port reachable on {address}"


def test_meshcat_default_server_would_be_reachable_which_is_why_we_replace_it():
    """Guard for the reason of the custom server: meshcat's bridge listens everywhere.

    If a meshcat release fixes this, the test fails and the workaround can be reviewed.
    """
    address = non_loopback_ipv4()
    if address is None:
        pytest.skip("this machine has no non-loopback IPv4 address to test against")
    code = (
        "import asyncio; asyncio.set_event_loop(asyncio.new_event_loop())\n"
        "from meshcat.servers.zmqserver import ZMQWebSocketBridge\n"
        "b = ZMQWebSocketBridge(host='127.0.0.1')\n"
        "print(b.fileserver_port, flush=True)\n"
        "b.run()\n"
    )
    import sys

    proc = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE,
                            stderr=subprocess.DEVNULL, text=True)
    try:
        port = int(proc.stdout.readline())
        assert _connects("127.0.0.1", port)
        assert _connects(address, port)
    finally:
        proc.terminate()
        proc.wait(timeout=10)


def test_close_stops_the_server():
    viewer = ArmViewer(arm_or_model())
    port = viewer.server_port
    server = viewer._server
    try:
        assert _connects("127.0.0.1", port)
    finally:
        viewer.close()
    assert not server.running
    assert not _connects("127.0.0.1", port)
    viewer.close()  # idempotent


def test_serve_false_starts_no_server():
    viewer = ArmViewer(arm_or_model(), serve=False)
    assert viewer.url is None and viewer.server_port is None


def test_default_viewer_is_the_exo_ul7_and_gives_its_url():
    with ArmViewer() as viewer:
        assert viewer.url.startswith("http://127.0.0.1:") and viewer.url.endswith("/static/")
        assert viewer.frames == ("shoulder", "elbow", "wrist", "hand")
        assert viewer.model.nq == 7


def test_server_exits_when_its_owner_is_killed(tmp_path):
    import os
    import signal
    import sys
    import time

    if not os.path.isdir("/proc"):
        pytest.skip("needs /proc to see whether the server process is alive")
    code = ("from armposture.viz._server import LoopbackServer\n"
            "s = LoopbackServer()\nprint(s.pid, s.web_port, flush=True)\n"
            "import time; time.sleep(60)\n")
    owner = subprocess.Popen([sys.executable, "-c", code], stdout=subprocess.PIPE, text=True)
    try:
        pid, port = map(int, owner.stdout.readline().split())
        assert _connects("127.0.0.1", port)
    finally:
        os.kill(owner.pid, signal.SIGKILL)
        owner.wait()
    deadline = time.monotonic() + 10
    while time.monotonic() < deadline and _connects("127.0.0.1", port):
        time.sleep(0.1)
    assert not _connects("127.0.0.1", port), "orphaned server still listening"
    deadline = time.monotonic() + 5
    while time.monotonic() < deadline and _alive(pid):
        time.sleep(0.1)
    assert not _alive(pid), "orphaned server process still running"


def _alive(pid: int) -> bool:
    """Running (a zombie waiting for its new parent to reap it has exited)."""
    try:
        with open(f"/proc/{pid}/stat", encoding="utf-8") as handle:
            return handle.read().rsplit(")", 1)[1].split()[0] != "Z"
    except FileNotFoundError:
        return False
