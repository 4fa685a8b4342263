import os
import pathlib

import pytest


@pytest.fixture(scope="session")
def data_dir() -> pathlib.Path:
    return pathlib.Path(os.environ.get("HITMM_TEST_DATA_DIR", pathlib.Path(__file__).parents[2] / "data"))


@pytest.fixture(scope="session")
def cmu_pair(data_dir):
    return str(data_dir / "cmu" / "20_07.bvh"), str(data_dir / "cmu" / "21_07.bvh")


@pytest.fixture(scope="session")
def cli():
    """The hitmm command built by CMake (ctest sets HITMM_CLI)."""
    path = os.environ.get("HITMM_CLI")
    if not path:
        pytest.skip("HITMM_CLI is not set (run through ctest)")
    return path
