from __future__ import annotations

from pathlib import Path

import pytest

from exrap_drive.envs.home import home_vocabulary

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="session")
def vocab():
    return home_vocabulary()


@pytest.fixture
def lexical_scenario(tmp_path):
    """A small household scenario on the lexical retriever (fast), written to a temp folder."""
    path = tmp_path / "scenarios" / "tiny.toml"
    path.parent.mkdir()
    path.write_text(
        'env = "home"\nprofile = "virtualhome"\ninstructions = "virtualhome"\n'
        'scale = 3\nsteps = 30\nseeds = 2\nretriever = "lexical"\n'
    )
    return path
