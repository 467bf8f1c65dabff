"""Property: whatever a user does to the shipped scenarios and network files, a run exits 0 or 2,
never shows a traceback, and writes nothing outside its output folder (issue 12).

Bounded for CI (EXRAP_FUZZ_EXAMPLES raises it); each example is a 2-step episode of the random
agent on the lexical retriever, so it stays fast. benchmarks/fuzz_cli.py is the long campaign.
"""

from __future__ import annotations

import contextlib
import io
import os
import random
import shutil
import tempfile
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from exrap_drive.cli import main
from tests.fuzz.mutations import DRIVE, VICTIM, allowed_writes, mutate_network, mutate_scenario

EXAMPLES = int(os.environ.get("EXRAP_FUZZ_EXAMPLES", "25"))
FUZZ = settings(max_examples=EXAMPLES, deadline=None, derandomize=True, database=None,
                suppress_health_check=[HealthCheck.too_slow, HealthCheck.function_scoped_fixture])


@pytest.fixture(scope="module")
def sandbox_root(tmp_path_factory):
    return tmp_path_factory.mktemp("fuzz")


@pytest.fixture(scope="module", autouse=True)
def _caches(sandbox_root):
    """Caches (routes, LM) in the sandbox, shared by the examples."""
    mp = pytest.MonkeyPatch()
    mp.setenv("XDG_CACHE_HOME", str(sandbox_root / "cache"))
    yield
    mp.undo()


def _run(argv: list[str]) -> tuple[int, str]:
    err = io.StringIO()
    with contextlib.redirect_stderr(err), contextlib.redirect_stdout(io.StringIO()):
        rc = main(argv)
    return rc, err.getvalue()


def _check(sandbox: Path, scenario: Path, argv_extra: list[str], what: str) -> None:
    out = sandbox / "a" / "b" / "c" / "d" / "e" / "out"
    rc, err = _run(["run", str(scenario), "--seed", "0", "--steps", "2", "--agent", "random", "--quiet",
                    "--out", str(out), *argv_extra])
    assert rc in (0, 2), f"{what}: exit {rc}: {err}"
    assert "Traceback" not in err and "internal error" not in err, f"{what}: {err}"
    if rc == 2:
        assert not out.exists(), f"{what}: refused, yet {out} was written"
        assert len(err.strip().splitlines()) == 1, f"{what}: {err}"
    stray = allowed_writes(sandbox, [out, sandbox / "in", sandbox.parent / "cache"])
    assert not stray, f"{what}: wrote outside the output folder: {stray}"
    assert not (sandbox / VICTIM).exists()


@FUZZ
@given(st.randoms(use_true_random=False))
def test_mutated_scenarios(sandbox_root, rng: random.Random):
    sandbox = Path(tempfile.mkdtemp(dir=sandbox_root))
    try:
        (sandbox / "in").mkdir()
        text, name = mutate_scenario(rng)
        sc = sandbox / "in" / name
        sc.write_text(text, encoding="utf-8")
        _check(sandbox, sc, [], f"{name}:\n{text}")
    finally:
        shutil.rmtree(sandbox, ignore_errors=True)


@FUZZ
@given(st.randoms(use_true_random=False))
def test_mutated_network_files(sandbox_root, rng: random.Random):
    sandbox = Path(tempfile.mkdtemp(dir=sandbox_root))
    try:
        net = sandbox / "in" / "net"
        net.parent.mkdir()
        what = mutate_network(rng, net, sandbox)
        sc = sandbox / "in" / "d.toml"
        sc.write_text(DRIVE.format(net=net))
        _check(sandbox, sc, [], what)
    finally:
        shutil.rmtree(sandbox, ignore_errors=True)
