"""Shared test setup: the `smoke` marker and a copy of the workflow to run in a temp dir."""
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SNAKEMAKE = "/usr/bin/snakemake"
# What a fresh clone holds that the workflow needs (results/, build/, logs/ stay behind).
SOURCES = ["workflow", "config", "figures", "shearcell_analysis", "paper_checks", "tests", "kernel",
           "CMakeLists.txt", "docs"]


def pytest_configure(config):
    config.addinivalue_line("markers", "smoke: runs the smoke workflow end to end with the real kernel (minutes)")


def copy_workflow(dest):
    ignore = shutil.ignore_patterns("__pycache__", "*.pyc", ".pytest_cache")
    for name in SOURCES:
        src = ROOT / name
        if src.is_dir():
            shutil.copytree(src, dest / name, ignore=ignore)
        elif src.exists():
            shutil.copy2(src, dest / name)
    return dest


def snakemake(args, cwd, timeout=900):
    return subprocess.run([SNAKEMAKE, *args], cwd=cwd, capture_output=True, text=True, timeout=timeout)


@pytest.fixture
def workdir(tmp_path):
    return copy_workflow(tmp_path / "shearcell")
