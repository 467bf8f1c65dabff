"""Every `$ exrap-drive interpret ...` example in README.md, run, with the output it shows."""

from __future__ import annotations

import shlex
from pathlib import Path

import pytest

from exrap_drive.cli import main

ROOT = Path(__file__).resolve().parents[1]


def readme_examples() -> list[tuple[list[str], list[str]]]:
    """(argv, expected output lines) for each `$ exrap-drive interpret` line in a code block."""
    out, cur, block = [], None, False
    for line in (ROOT / "README.md").read_text().splitlines():
        if line.startswith("```"):
            block = not block
            if cur is not None:
                out.append(cur)
                cur = None
            continue
        if not block:
            continue
        if line.startswith("$ exrap-drive "):
            if cur is not None:
                out.append(cur)
            argv = shlex.split(line[len("$ exrap-drive "):])
            cur = (argv, []) if argv[0] == "interpret" else None
        elif cur is not None:
            cur[1].append(line)
    return out


def test_the_readme_has_interpreter_examples():
    examples = readme_examples()
    assert len(examples) >= 3
    said = " ".join(" ".join(a) for a, _ in examples)
    assert "If the radio is on, silence the radio." in said  # issue 21, item 7


@pytest.mark.slow
@pytest.mark.parametrize("argv,expected", readme_examples(), ids=lambda x: x[1] if isinstance(x, list) and x and
                         x[0] == "interpret" else None)
def test_readme_interpret_example(argv, expected, capsys, monkeypatch):
    monkeypatch.chdir(ROOT)
    rc = main(argv)
    printed = capsys.readouterr().out.splitlines()
    assert printed == expected
    refused = any(line.startswith("  refused:") for line in expected)
    assert rc == (2 if refused else 0)
