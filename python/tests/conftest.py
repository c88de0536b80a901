"""Shared fixtures: the CLI binary of this checkout (built once with cargo), scene files and helpers.

The binary: $ENSKOG_CLI if set, else `cargo build --bin enskog` at the repository root (honouring
$CARGO_TARGET_DIR; in CI `cargo test` has built it already, so this is a no-op).
"""

import json
import math
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]
SCENES = REPO / "scenes"

# The embedded default scene (scenes/fig1.toml) as a dict.
FIG1 = {
    "dimension": 3,
    "volume_fraction": 0.00785,
    "species": [
        {"mass": 10.0, "diameter": 0.01, "volume_share": 0.5},
        {"mass": 1.0, "diameter": 0.01, "volume_share": 0.5},
    ],
    "restitution": {"alpha": 0.9},
    "bath": {"gamma_b": 0.1, "xi_b2": 0.2, "beta": 1.0, "lambda": 2.0},
    "contact": {"model": "bmcsl"},
}


def physics(name: str) -> str:
    """The TOML of scenes/NAME.toml without its [md] and [dsmc] tables (as tests/common does)."""
    text = (SCENES / f"{name}.toml").read_text()
    ends = [i for i in (text.find("\n[md]"), text.find("\n[dsmc]")) if i >= 0]
    return text[: min(ends)].rstrip() + "\n" if ends else text


# Small runs (the tables of tests/dsmc_cli.rs and tests/md_cli.rs): about a second each.
DSMC_TABLE = {
    "particles": 500,
    "dt": 0.1,
    "equilibration": 5.0,
    "duration": 20.0,
    "sample_every": 0.5,
    "replicas": 2,
    "seed": 3,
}
MD_TABLE = {
    "particles": 300,
    "dt": 0.05,
    "equilibration": 5.0,
    "duration": 10.0,
    "sample_every": 0.5,
    "replicas": 2,
    "seed": 3,
    "noise": "paper-uniform",
    "initial_temperature": 1.0,
}


def toml_value(v) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        if math.isinf(v):
            return "inf" if v > 0 else "-inf"
        return repr(v)
    if isinstance(v, str):
        return json.dumps(v)
    raise TypeError(v)


def to_toml(scene: dict) -> str:
    """A scene dict as a TOML file (scalars, tables, arrays of tables: the scene schema)."""
    lines = [f"{k} = {toml_value(v)}" for k, v in scene.items() if not isinstance(v, (dict, list))]
    for k, v in scene.items():
        if isinstance(v, dict):
            lines += ["", f"[{k}]"] + [f"{a} = {toml_value(b)}" for a, b in v.items()]
        elif isinstance(v, list):
            for item in v:
                lines += ["", f"[[{k}]]"] + [f"{a} = {toml_value(b)}" for a, b in item.items()]
    return "\n".join(lines) + "\n"


def table(name: str, keys: dict) -> str:
    return f"\n[{name}]\n" + "".join(f"{k} = {toml_value(v)}\n" for k, v in keys.items())


@pytest.fixture(scope="session")
def cli_path() -> Path:
    if os.environ.get("ENSKOG_CLI"):
        return Path(os.environ["ENSKOG_CLI"])
    out = subprocess.run(
        ["cargo", "build", "--bin", "enskog", "--message-format=json-render-diagnostics"],
        cwd=REPO,
        stdout=subprocess.PIPE,
        text=True,
        check=True,
    ).stdout
    for line in out.splitlines():
        msg = json.loads(line)
        if msg.get("reason") == "compiler-artifact" and msg["target"]["name"] == "enskog" and msg.get("executable"):
            return Path(msg["executable"])
    raise RuntimeError("cargo built no `enskog` executable")


class Cli:
    """Runs the enskog binary."""

    def __init__(self, path: Path):
        self.path = path

    def run(self, *args) -> subprocess.CompletedProcess:
        return subprocess.run([str(self.path), *map(str, args)], capture_output=True, text=True, cwd=REPO)

    def json(self, *args):
        p = self.run(*args, "--json")
        assert p.returncode == 0, p.stderr
        return json.loads(p.stdout)

    def error(self, *args, code=2) -> str:
        """The message of a failing command: stderr without `error: ` (and without warnings)."""
        p = self.run(*args)
        assert p.returncode == code, (p.returncode, p.stdout, p.stderr)
        text = p.stderr
        start = text.index("error: ")
        return text[start + len("error: ") :].rstrip("\n")


def source_hash() -> str:
    """The hash python/build.rs records in `enskog._source_hash`, of this checkout's Cargo.toml and src/."""
    files = ["Cargo.toml"] + sorted(p.relative_to(REPO).as_posix() for p in (REPO / "src").rglob("*") if p.is_file())
    h = 0xCBF29CE484222325
    for name in sorted(files):
        for data in (name.encode(), (REPO / name).read_bytes()):
            for b in data + b"\0":
                h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return f"{h:016x}"


@pytest.fixture(scope="session")
def cli(cli_path) -> Cli:
    import enskog

    built = getattr(enskog, "_source_hash", "unknown")
    if built != "unknown" and built != source_hash():
        pytest.fail(
            "the installed module `enskog` was built from other sources than this checkout's src/ (edited since?): "
            "reinstall it with `pip install ./python` before comparing it with the CLI",
            pytrace=False,
        )
    return Cli(cli_path)


@pytest.fixture
def write(tmp_path):
    """write(text, name="scene.toml") -> path of a new scene file."""

    def w(text: str, name: str = "scene.toml") -> Path:
        p = tmp_path / name
        p.write_text(text)
        return p

    return w


def same(a, b) -> bool:
    """JSON-like equality with NaN == NaN."""
    if isinstance(a, float) and isinstance(b, float) and math.isnan(a) and math.isnan(b):
        return True
    return a == b


def _as_float(v):
    if v is None:
        return math.nan
    if isinstance(v, list):
        return [_as_float(x) for x in v]
    return float(v)


def _key_column(items: list, key: str) -> list:
    """The values of `key` in a list of records (or in nested lists of records, keeping the nesting)."""
    return [item[key] if isinstance(item, dict) else _key_column(item, key) for item in items]


def _first_record(items):
    while isinstance(items, list) and items:
        items = items[0]
    return items if isinstance(items, dict) else None


def assert_matches(got, want, where: str = "") -> None:
    """`got` (a converted record: numpy arrays, dicts of columns) holds exactly the CLI's JSON `want`: numeric
    lists as float64 arrays with null as NaN, lists of records as a dict of columns per key, recursively."""
    import numpy as np

    if isinstance(got, np.ndarray):
        assert got.dtype == np.float64, where
        expected = np.array(_as_float(want), dtype=float)
        assert got.shape == expected.shape, (where, got.shape, expected.shape)
        np.testing.assert_array_equal(got, expected, err_msg=where)
    elif isinstance(got, dict) and isinstance(want, list):
        record = _first_record(want)
        assert record is not None and set(got) == set(record), (where, set(got), record)
        for k in got:
            assert_matches(got[k], _key_column(want, k), f"{where}.{k}")
    elif isinstance(got, dict):
        assert isinstance(want, dict) and set(got) == set(want), (where, set(got) ^ set(want or {}))
        for k in got:
            assert_matches(got[k], want[k], f"{where}.{k}")
    elif isinstance(got, list):
        assert isinstance(want, list) and len(got) == len(want), where
        for i, (g, w) in enumerate(zip(got, want)):
            assert_matches(g, w, f"{where}[{i}]")
    else:
        assert same(got, want), (where, got, want)
