"""`phong lab` as a process: its address line, Ctrl-C, the host warning, bad options."""

import json
import signal
import subprocess
import time

import numpy as np
from labtools import PHONG, start_lab, stop_lab

from phong.cli import main
from phong.lab.server import ZLIB, is_loopback


def test_ctrl_c_stops_the_server_cleanly_with_a_client_connected():
    from websockets.sync.client import connect

    lab = start_lab("torus")
    try:
        with connect(f"ws://127.0.0.1:{lab.port}/ws?token={lab.token}", max_size=None) as ws:
            ws.send(json.dumps({"type": "state", "seq": 1, "state": {"size": [64, 64]}}))
            header = np.frombuffer(ws.recv(timeout=60)[:16], "<u4")
            assert header.tolist() == [ZLIB, 1, 64, 64]
            t0 = time.monotonic()
            lab.proc.send_signal(signal.SIGINT)
            rc = lab.proc.wait(20)
            took = time.monotonic() - t0
        err = lab.proc.stderr.read()
        assert rc == 0, err
        assert "phong lab: stopped" in err and "Traceback" not in err, err
        assert took < 10
    finally:
        stop_lab(lab)


def test_a_saved_state_file_starts_the_lab_with_it(tmp_path):
    from websockets.sync.client import connect

    path = tmp_path / "state.json"
    path.write_text(json.dumps({"mesh": {"source": "cube"}, "material": {"shininess": 7}}))
    lab = start_lab(str(path))
    try:
        import urllib.request

        html = urllib.request.urlopen(lab.url).read().decode()
        init = json.loads(html.split("const init = ", 1)[1].split(";\n", 1)[0])
        assert init["state"]["mesh"]["source"] == "cube" and init["state"]["material"]["shininess"] == 7
        with connect(f"ws://127.0.0.1:{lab.port}/ws?token={lab.token}"):
            pass
    finally:
        stop_lab(lab)


def test_non_loopback_host_warns_and_bad_options_are_refused(capsys):
    assert is_loopback("127.0.0.1") and is_loopback("::1") and is_loopback("localhost")
    assert not is_loopback("0.0.0.0") and not is_loopback("192.0.2.1") and not is_loopback("example.org")
    assert main(["lab", "nosuchmesh.obj", "--no-browser"]) == 2
    assert "mesh must be one of sphere" in capsys.readouterr().err
    assert main(["lab", "--port", "70000", "--no-browser"]) == 2
    assert "--port must be in [0, 65535]" in capsys.readouterr().err
    # the warning is printed before the server starts; a TEST-NET address cannot be bound
    p = subprocess.run([PHONG, "lab", "--host", "192.0.2.1", "--no-browser"],
                       capture_output=True, text=True, timeout=60)
    assert p.returncode == 2
    assert "warning: --host 192.0.2.1 is not a loopback address" in p.stderr
    assert "cannot listen on 192.0.2.1:0" in p.stderr
