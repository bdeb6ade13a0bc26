"""Before the first simulation: how many the run will make and about how long they take on the
cores it was given; while they run: how many are done, of how many.

A run's cost is its particle-steps: disks × (relaxation + shear time) / dt, each read from the
kernel's own `shearcell validate` of the run's config (`derived.n_disks`, `derived.dt`,
`derived.shear_time`, `protocol.relax_time`); the compression before them is left out (a few per
cent of a run). Times are particle-steps × the kernel's CPU time per particle-step: the one in
SHEARCELL_NS_PER_PARTICLE_STEP if set (`shearcell bench` prints yours last), else the one the
recorded run measured (docs/data/numbers.json, `main_job.ns_per_particle_step_cpu`, on the CPU
it names). The workflow runs one thread per simulation, side by side, so the wall time is the
longest-first schedule of the runs over the cores. The reductions, figures and checks are not
in it.
"""
import json
import os
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent
ENV_NS = "SHEARCELL_NS_PER_PARTICLE_STEP"


def particle_steps(validated):
    """Particle-steps of one run from its `shearcell validate` output (compression left out)."""
    d = validated["derived"]
    return d["n_disks"] * (validated["protocol"]["relax_time"] + d["shear_time"]) / d["dt"]


def wall_seconds(durations, cores):
    """Makespan of independent one-core jobs on `cores` cores, longest first: what Snakemake's
    scheduler does with runs that all become ready together."""
    cores = max(1, int(cores or 1))
    load = [0.0] * cores
    for d in sorted(durations, reverse=True):
        i = load.index(min(load))
        load[i] += d
    return max(load, default=0.0)


def ns_per_particle_step(root=ROOT, environ=os.environ):
    """(ns, where it comes from), or (None, why not)."""
    if environ.get(ENV_NS):
        return float(environ[ENV_NS]), f"{ENV_NS}"
    try:
        n = json.loads((Path(root) / "docs" / "data" / "numbers.json").read_text())
        ns = n["main_job"]["ns_per_particle_step_cpu"]
        if ns:
            return float(ns), (f"the kernel's CPU time per particle-step in docs/data/numbers.json "
                               f"(profile {n['source'].get('profile')}, {n['source'].get('cpu')})")
    except (OSError, KeyError, ValueError, TypeError):
        pass
    return None, f"no ns per particle-step recorded (set {ENV_NS})"


def validate_all(kernel, configs):
    """{run id: the kernel's resolved config} for the runs whose kernel said so; the seeds of a
    study point share everything validate reports, so one call per config hash (the run id
    less its seed) serves them all."""
    if not Path(kernel).is_file() or not os.access(kernel, os.X_OK):
        return {}
    by_hash = {}
    for rid in sorted(configs):
        by_hash.setdefault(rid.rsplit("-s", 1)[0], rid)
    out_by_hash = {}
    with tempfile.TemporaryDirectory() as tmp:
        for h, rid in by_hash.items():
            path = Path(tmp) / f"{h}.json"
            path.write_text(json.dumps(configs[rid]))
            try:
                res = subprocess.run([str(kernel), "validate", str(path)], capture_output=True, text=True,
                                     timeout=60)
                doc = json.loads(res.stdout) if res.returncode == 0 else None
                particle_steps(doc)
                out_by_hash[h] = doc
            except (OSError, subprocess.SubprocessError, ValueError, KeyError, TypeError):
                continue
    return {rid: out_by_hash[rid.rsplit("-s", 1)[0]] for rid in configs if rid.rsplit("-s", 1)[0] in out_by_hash}


def pending_simulations(workflow, run_ids, rule="simulate"):
    """Run ids of this DAG's `rule` jobs; where Snakemake does not show its DAG, the plan's runs
    that have no result file yet."""
    try:
        return sorted(job.wildcards_dict["run_id"] for job in workflow.persistence.dag.needrun_jobs()
                      if job.rule.name == rule)
    except (AttributeError, KeyError, TypeError):
        return [rid for rid in run_ids if not Path(f"results/runs/{rid}/run.h5").exists()]


@dataclass
class Estimate:
    simulations: int
    planned: int
    cores: int
    particle_steps: float = None
    core_s: float = None
    wall_s: float = None
    ns: float = None
    ns_source: str = ""
    missing: str = ""


def estimate(run_ids, planned, configs, kernel, cores, root=ROOT, environ=os.environ):
    """The estimate for the simulations `run_ids` (of `planned` in the plan) on `cores` cores."""
    est = Estimate(simulations=len(run_ids), planned=planned, cores=max(1, int(cores or 1)))
    if not run_ids:
        return est
    ns, est.ns_source = ns_per_particle_step(root, environ)
    validated = validate_all(kernel, {rid: configs[rid] for rid in run_ids})
    if ns is None:
        est.missing = est.ns_source
    elif len(validated) < len(run_ids):
        est.missing = (f"the kernel {kernel} is not built yet (./install.sh or the build rule builds it)"
                       if not Path(kernel).is_file() else f"`{kernel} validate` did not give dt and disk counts")
    else:
        steps = {rid: particle_steps(validated[rid]) for rid in run_ids}
        est.ns = ns
        est.particle_steps = sum(steps.values())
        est.core_s = est.particle_steps * ns * 1e-9
        est.wall_s = wall_seconds([s * ns * 1e-9 for s in steps.values()], est.cores)
    return est


def _duration(s):
    return f"{s / 60:.0f} min" if s < 5400 else f"{s / 3600:.1f} h"


def describe(est):
    head = f"shearcell: this run makes {est.simulations} simulations (the plan has {est.planned})"
    if not est.simulations:
        return head + "."
    if est.wall_s is None:
        return f"{head}; no time estimate: {est.missing}."
    return (f"{head}: about {_duration(est.wall_s)} of wall time on {est.cores} free cores, "
            f"{_duration(est.core_s)} of CPU ({est.particle_steps:.2g} particle-steps at {est.ns:.3g} ns, "
            f"{est.ns_source}; relaxation and shear, not the compression, reductions or figures).")


class Progress:
    """A Snakemake log handler (logger.log_handler): says the estimate once the DAG is known
    (its job table is the first run_info message, in a dry run too), then, in a real run, a line
    "simulations k of N done" each time a simulate job finishes. Snakemake itself counts jobs of
    every rule, which says little about the hours left."""

    def __init__(self, say, planned, configs, kernel, cores, pending, dryrun, rule="simulate"):
        self.say, self.planned, self.configs, self.kernel = say, planned, configs, kernel
        self.cores, self.pending, self.dryrun, self.rule = cores, pending, dryrun, rule
        self.total, self.done, self.jobs, self.told = None, 0, set(), False

    def __call__(self, msg):
        level = msg.get("level")
        if level == "run_info" and not self.told:
            self.told = True
            run_ids = self.pending()
            self.total = len(run_ids)
            self.say(describe(estimate(run_ids, self.planned, self.configs, self.kernel, self.cores())))
        elif self.dryrun:
            return
        elif level == "job_info" and msg.get("name") == self.rule:
            self.jobs.add(msg.get("jobid"))
        elif level == "job_finished" and msg.get("jobid") in self.jobs:
            self.jobs.discard(msg.get("jobid"))
            self.done += 1
            self.say(f"shearcell: simulations {self.done} of {self.total} done")
