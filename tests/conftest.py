"""Shared test setup: the `smoke` marker and a copy of the workflow to run in a temp dir."""
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SNAKEMAKE = "/usr/bin/snakemake"


def pytest_configure(config):
    config.addinivalue_line("markers", "smoke: runs the smoke workflow end to end with the real kernel (minutes)")
    config.addinivalue_line("markers", "slurm: the smoke workflow through a real local SLURM cluster (~15 min, root); "
                            "runs only when asked for: -m slurm")


def pytest_collection_modifyitems(config, items):
    """Tests marked slurm run only when the -m expression names them (docs/slurm.md)."""
    if "slurm" in (config.getoption("markexpr") or ""):
        return
    keep = [item for item in items if "slurm" not in item.keywords]
    if len(keep) != len(items):
        config.hook.pytest_deselected(items=[item for item in items if "slurm" in item.keywords])
        items[:] = keep


def copy_workflow(dest):
    """What a fresh clone of the working tree holds: tracked and untracked-but-not-ignored
    files (so results/, build/, logs/ stay behind)."""
    files = subprocess.run(["git", "-C", str(ROOT), "ls-files", "-z", "--cached", "--others", "--exclude-standard"],
                           capture_output=True, text=True, check=True).stdout.split("\0")
    for name in filter(None, files):
        src = ROOT / name
        if src.is_file():
            (dest / name).parent.mkdir(parents=True, exist_ok=True)
            shutil.copy2(src, dest / name)
    return dest


def snakemake(args, cwd, timeout=900):
    return subprocess.run([SNAKEMAKE, *args], cwd=cwd, capture_output=True, text=True, timeout=timeout)


@pytest.fixture
def workdir(tmp_path):
    return copy_workflow(tmp_path / "shearcell")
