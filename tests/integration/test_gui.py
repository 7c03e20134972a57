"""`ecas run --gui`: sumo-gui through TraCI, the ego followed, its planned path drawn; headless under Xvfb."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
import time

import numpy as np
import pytest

pytestmark = pytest.mark.skipif(
    shutil.which("Xvfb") is None, reason="Xvfb is not installed (apt-get install xvfb): no headless display"
)


@pytest.fixture(scope="module")
def display():
    num = 90 + os.getpid() % 9
    proc = subprocess.Popen(
        ["Xvfb", f":{num}", "-screen", "0", "1280x1024x24", "-nolisten", "tcp"],
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
    )
    time.sleep(1.0)
    if proc.poll() is not None:
        pytest.skip(f"Xvfb could not start on :{num}")
    yield f":{num}"
    proc.terminate()
    proc.wait(5)


def test_gui_screenshot_shows_the_ego_and_its_planned_path(display, tmp_path):
    """The default scenario in sumo-gui: a screenshot at t = 10 s exists, and it shows the ego (SUMO
    draws it in its colour, red) and the planned path (the polygon ECAS draws, light blue): at least
    50 pixels of each colour (a 1200x700 view zoomed on the ego; the ego alone covers several
    hundred)."""
    shot = tmp_path / "gui.png"
    env = dict(os.environ, DISPLAY=display)
    r = subprocess.run(
        [
            sys.executable,
            "-m",
            "ecas.tools.cli",
            "run",
            "--gui",
            "--screenshot",
            str(shot),
            "--out",
            str(tmp_path / "out"),
            "--no-plots",
            "--can",
            "none",
            "--duration",
            "12",
        ],
        capture_output=True,
        text=True,
        env=env,
        timeout=180,
    )
    assert r.returncode == 0, r.stderr[-2000:]
    assert shot.exists() and shot.stat().st_size > 1000
    import matplotlib.image as mpimg

    img = (mpimg.imread(shot)[..., :3] * 255).astype(int)
    red = np.sum((img[..., 0] > 200) & (img[..., 1] < 60) & (img[..., 2] < 60))
    blue = np.sum((img[..., 0] < 60) & (abs(img[..., 1] - 190) < 40) & (img[..., 2] > 200))
    assert red > 50 and blue > 50, (red, blue)
