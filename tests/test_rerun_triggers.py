"""What reruns what: a kernel rebuild and every simulation follow only from a change that can
change a result (kernel/src, the build files); a kernel unit test, a README, the docs or the
results page rerun no simulation, and the results page re-reduces nothing. Dry runs on a
workflow whose every output exists and is up to date."""
import os
import re
import time

import h5py
from conftest import snakemake

from shearcell_analysis import contract

SMOKE = ["--configfile", "config/smoke.yaml"]


def job_counts(res):
    assert res.returncode == 0, res.stdout[-3000:] + res.stderr[-3000:]
    out = res.stdout + res.stderr
    if "Nothing to be done" in out:
        return {}
    return {k: int(v) for k, v in re.findall(r"^(\w+)\s+(\d+)\s+\d+\s+\d+\s*$", out, re.M) if k != "total"}


def sealed_h5(path):
    with h5py.File(path, "w", userblock_size=contract.USERBLOCK) as f:
        f["x"] = 1
    contract.seal_result(path)


def up_to_date(workdir):
    """Every output of `all` made (empty stand-ins; sealed stand-ins for the files the workflow
    checks for damage while the DAG is built: run, reduced and study files), then `--touch`ed in
    DAG order, so the DAG has nothing to do."""
    res = snakemake(["--summary", "--cores", "1", "all", *SMOKE], workdir)
    assert res.returncode == 0, res.stderr[-3000:]
    files = [line.split("\t")[0] for line in res.stdout.splitlines()[1:] if "\t" in line]
    assert any(f.endswith("run.h5") for f in files) and "build/bin/shearcell" in files
    runs = [f for f in files if re.match(r"results/runs/[\w-]+/run.h5$", f)]
    files += [f"results/benchmarks/simulate/{f.split('/')[2]}.tsv" for f in runs]
    for f in files:
        p = workdir / f
        p.parent.mkdir(parents=True, exist_ok=True)
        if f.startswith("results/") and f.endswith((".h5", ".nc")):
            sealed_h5(p)
        else:
            p.write_text("s\n1\n" if f.endswith(".tsv") else "")
    res = snakemake(["--touch", "--cores", "1", "all", *SMOKE], workdir)
    assert res.returncode == 0, res.stderr[-3000:]
    return len(runs)


def edit(workdir, *names, later=100):
    """Change each file's content (a comment line) and make it newer than every output:
    Snakemake 7.21 ignores a newer input whose checksum it recorded unchanged, so a bare
    touch is not an edit."""
    t = time.time() + later
    for name in names:
        p = workdir / name
        assert p.exists(), name
        mark = {".py": "# edited\n", ".yaml": "# edited\n", ".md": "\nedited\n", ".txt": "# edited\n"}.get(p.suffix, "// edited\n")
        p.write_text(p.read_text() + mark)
        os.utime(p, (t, t))


def test_only_result_changes_rerun_simulations(workdir):
    n_runs = up_to_date(workdir)
    assert job_counts(snakemake(["-n", "--cores", "1", "all", *SMOKE], workdir)) == {}

    # edits of the kernel unit tests and their CMake file, the folder READMEs, README, docs,
    # the page code
    harmless = ["kernel/tests/test_walls.cpp", "kernel/tests/CMakeLists.txt", "kernel/src/model/README.md",
                "README.md", "docs/workflow.md", "docs/config.md", "docs/data-format.md", "workflow/lib/page.py"]
    edit(workdir, *harmless)
    jobs = job_counts(snakemake(["-n", "--cores", "1", "all", *SMOKE], workdir))
    assert jobs == {"page": 1, "all": 1}, jobs

    # how the paper drew each figure (claims.yaml `figures`, read by figures/_common.py) redraws
    # every figure and reruns the checks, and reduces nothing
    edit(workdir, "paper_checks/claims.yaml", later=150)
    jobs = job_counts(snakemake(["-n", "--cores", "1", "all", *SMOKE], workdir))
    n_figures = len(list((workdir / "results" / "figures").glob("fig*.pdf")))
    assert n_figures > 0 and jobs.get("figure") == n_figures and jobs.get("checks") == 1, jobs
    assert "reduce_run" not in jobs and "simulate" not in jobs, jobs

    # the reduction code re-reduces every run, simulates none
    edit(workdir, "shearcell_analysis/reduce.py", later=200)
    jobs = job_counts(snakemake(["-n", "--cores", "1", "all", *SMOKE], workdir))
    assert jobs.get("reduce_run") == n_runs and "simulate" not in jobs and "build_kernel" not in jobs, jobs

    # a kernel source rebuilds the kernel and reruns every simulation
    edit(workdir, "kernel/src/model/contact_law.hpp", later=300)
    jobs = job_counts(snakemake(["-n", "--cores", "1", "all", *SMOKE], workdir))
    assert jobs.get("build_kernel") == 1 and jobs.get("simulate") == n_runs, jobs
