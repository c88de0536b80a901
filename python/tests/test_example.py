"""examples/python/fig3.py runs (matplotlib, Agg backend) and writes a PNG."""

import os
import subprocess
import sys

import pytest

from conftest import REPO


def test_fig3_writes_a_png(tmp_path):
    pytest.importorskip("matplotlib")
    out = tmp_path / "fig3.png"
    p = subprocess.run(
        [sys.executable, str(REPO / "examples" / "python" / "fig3.py"), str(out)],
        capture_output=True,
        text=True,
        timeout=300,
        # No display: the script must choose the Agg backend itself.
        env={k: v for k, v in os.environ.items() if k not in ("DISPLAY", "MPLBACKEND")},
    )
    assert p.returncode == 0, p.stderr
    assert p.stdout.strip() == str(out)
    data = out.read_bytes()
    assert data[:8] == b"\x89PNG\r\n\x1a\n" and len(data) > 20_000
