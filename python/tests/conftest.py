import os
import pathlib

import pytest

import anticipate

SOURCE_DIR = pathlib.Path(os.environ.get("ANTICIPATE_SOURCE_DIR", pathlib.Path(__file__).resolve().parents[2]))


@pytest.fixture(scope="session")
def arm2dof():
    return anticipate.load_scene(str(SOURCE_DIR / "scenes" / "paper_arm2dof.yaml"))


@pytest.fixture(scope="session")
def cli():
    path = os.environ.get("ANTICIPATE_BINARY", str(SOURCE_DIR / "build" / "app" / "anticipate"))
    if not os.path.exists(path):
        pytest.fail(f"the anticipate program is not at {path} (set ANTICIPATE_BINARY)")
    return path
