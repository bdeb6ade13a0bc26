"""Shared test setup: the markers (unit, integration, smoke, slurm) and a copy of the workflow to
run in a temp dir."""
import re
import shutil
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent
SNAKEMAKE = "/usr/bin/snakemake"


# A test module is an integration test when it starts a process: the kernel binary, Snakemake
# (the workflow, in a copy made by copy_workflow), the fake kernel, LAMMPS or ParaView. Every
# other module tests Python code in this process, in seconds: a unit test.
STARTS_A_PROCESS = re.compile(r"\bsubprocess\b|\bcopy_workflow\b|\bsnakemake\(")


def pytest_configure(config):
    config.addinivalue_line("markers", "unit: tests Python code in the test process, no program started; -m unit")
    config.addinivalue_line("markers", "integration: starts the kernel, the workflow or another program; "
                            "-m integration")
    config.addinivalue_line("markers", "smoke: runs the smoke workflow end to end with the real kernel (minutes)")
    config.addinivalue_line("markers", "slurm: the smoke workflow through a real local SLURM cluster (~15 min, root); "
                            "runs only when asked for: -m slurm")


def _starts_a_process(module, cache={}):
    if module not in cache:
        cache[module] = bool(STARTS_A_PROCESS.search(Path(module).read_text(encoding="utf-8")))
    return cache[module]


def pytest_collection_modifyitems(config, items):
    """Every test marked unit or integration by its module; tests marked slurm run only when the
    -m expression names them (docs/slurm.md)."""
    for item in items:
        item.add_marker("integration" if _starts_a_process(str(item.fspath)) else "unit")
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
