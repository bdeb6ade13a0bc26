"""bench/paper_time.py on a synthetic run: a Snakemake log, benchmarks and kernel logs whose
totals are known."""
import json
import subprocess
import sys

from conftest import ROOT

LOG = """Building DAG of jobs...
[Wed Dec 16 05:00:00 2026]
rule build_kernel:
    output: build/bin/shearcell
    jobid: 1

[Wed Dec 16 05:00:10 2026]
Finished job 1.
[Wed Dec 16 05:00:10 2026]
rule simulate:
    input: build/bin/shearcell
    jobid: 2
    wildcards: run_id=aaa

[Wed Dec 16 05:00:10 2026]
rule simulate:
    jobid: 3
    wildcards: run_id=bbb

[Wed Dec 16 05:01:50 2026]
Finished job 2.
[Wed Dec 16 05:02:10 2026]
Finished job 3.
[Wed Dec 16 05:02:10 2026]
rule reduce_run:
    jobid: 4

[Wed Dec 16 05:02:40 2026]
Finished job 4.
[Wed Dec 16 05:02:40 2026]
localrule figures:
    jobid: 0

[Wed Dec 16 05:02:40 2026]
Finished job 0.
"""


def test_totals_of_a_synthetic_run(tmp_path):
    (tmp_path / ".snakemake" / "log").mkdir(parents=True)
    (tmp_path / ".snakemake" / "log" / "x.snakemake.log").write_text(LOG)
    bench = tmp_path / "results" / "benchmarks" / "simulate"
    bench.mkdir(parents=True)
    logs = tmp_path / "logs" / "simulate"
    logs.mkdir(parents=True)
    header = "s\th:m:s\tmax_rss\tmax_vms\tmax_uss\tmax_pss\tio_in\tio_out\tmean_load\tcpu_time\n"
    for rid, s, cpu, steps, loop, ns in (("aaa", 100.0, 90.0, 1000, 99.0, 10.0), ("bbb", 120.0, 110.0, 2000, 119.0, 11.9)):
        (bench / f"{rid}.tsv").write_text(header + f"{s}\t0:01:40\t1\t1\t1\t1\t0\t0\t90\t{cpu}\n")
        (logs / f"{rid}.log").write_text(f"shearcell: t = 1 s\nshearcell: done, {steps} steps in {loop} s "
                                          f"({ns:.2f} ns per particle-step), wrote results/runs/{rid}/run.h5\n")
    out = tmp_path / "out.json"
    r = subprocess.run([sys.executable, str(ROOT / "bench" / "paper_time.py"), "--root", str(tmp_path), "--cores", "2",
                        "--lammps-ns", "50", "--json", str(out)], capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    res = json.loads(out.read_text())
    assert res["wall_s"] == 160
    assert res["simulations"] == 2
    assert res["kernel_job_s"] == 220
    assert res["kernel_cpu_s"] == 200
    assert abs(res["kernel_share_of_core_time"] - 220 / 320) < 1e-12
    assert res["wall_with_a_simulation_running_s"] == 120  # 05:00:10 to 05:02:10
    assert res["before_first_simulation_s"] == 10 and res["after_last_simulation_s"] == 30
    ps = 99.0 / 10e-9 + 119.0 / 11.9e-9
    assert abs(res["particle_steps"] - ps) < 1e-3 * ps
    assert res["per_rule"]["reduce_run"]["seconds"] == 30
    assert res["dominant_rest"] == "reduce_run"
    assert abs(res["lammps_over_kernel"] - ps * 50e-9 / 200) < 1e-9
