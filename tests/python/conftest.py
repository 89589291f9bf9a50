"""Shared fixtures of the Python tests: the shipped configuration and policies, the rcdpr tool;
examples/python on the module path (the tests run its Python controller block)."""
import os
import sys

import pytest

import rcdpr

sys.path.insert(0, os.path.join(os.path.dirname(__file__), "..", "..", "examples", "python"))


@pytest.fixture(scope="session")
def default_config_path():
    return rcdpr.experiments.ShippedPath("config/default.yaml")


@pytest.fixture(scope="session")
def experiment_config(default_config_path):
    return rcdpr.experiments.LoadExperimentConfig(default_config_path)


@pytest.fixture(scope="session")
def rcdpr_tool():
    """The rcdpr tool of this build (ctest sets RCDPR_TOOL); tests that compare with it skip without it."""
    tool = os.environ.get("RCDPR_TOOL", "")
    if not tool or not os.path.exists(tool):
        pytest.skip("RCDPR_TOOL is not set (the tool is built with RCDPR_BUILD_EXAMPLES)")
    return tool
