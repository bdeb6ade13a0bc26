"""Run the kernel once and account for it: exit code, its last message, CPU seconds.

Used by the trade-off measurements (workflow/rules/tradeoff.smk, docs/accuracy.md). A run
that the kernel refuses (exit 2) or stops as unstable (exit 3) is a result of the sweep,
not an error of the workflow: the caller records it.
"""
from __future__ import annotations

import json
import os
import subprocess
import time
from dataclasses import dataclass
from pathlib import Path

EXIT_OK, EXIT_BAD_INPUT, EXIT_UNSTABLE = 0, 2, 3


@dataclass
class KernelRun:
    rc: int
    cpu_s: float        # user + system CPU seconds of the kernel process
    wall_s: float
    message: str        # the kernel's last stderr line (the reason of a refusal or a stop)
    out: Path

    @property
    def ok(self):
        return self.rc == EXIT_OK

    def status(self):
        return {EXIT_OK: "ok", EXIT_BAD_INPUT: "refused", EXIT_UNSTABLE: "unstable"}.get(self.rc, f"exit {self.rc}")


def validate(kernel: str, config: dict, workdir: Path) -> dict:
    """`shearcell validate`: the resolved config with `derived` (dt, t_c, e_n of each pair)."""
    Path(workdir).mkdir(parents=True, exist_ok=True)
    path = Path(workdir) / "validate.json"
    path.write_text(json.dumps(config))
    p = subprocess.run([kernel, "validate", str(path)], capture_output=True, text=True)
    if p.returncode != 0:
        raise ValueError(p.stderr.strip())
    return json.loads(p.stdout)


def run(kernel: str, config: dict, workdir: Path, name: str = "run", timeout: float | None = None) -> KernelRun:
    """Writes NAME.json in workdir, runs the kernel on it into NAME.h5, times it (CPU of the child)."""
    workdir = Path(workdir)
    workdir.mkdir(parents=True, exist_ok=True)
    cfg = workdir / f"{name}.json"
    out = workdir / f"{name}.h5"
    cfg.write_text(json.dumps(config, indent=1))
    for stale in (out, Path(str(out) + ".ckpt"), Path(str(out) + ".ckpt.data")):
        stale.unlink(missing_ok=True)
    t0 = time.monotonic()
    with open(workdir / f"{name}.log", "w", encoding="utf-8") as log:
        proc = subprocess.Popen([kernel, "run", str(cfg), "-o", str(out), "--quiet"], stdout=log, stderr=log)
        try:
            _, status, usage = _wait4(proc, timeout)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()
            raise
    wall = time.monotonic() - t0
    rc = os.waitstatus_to_exitcode(status)
    lines = [ln for ln in (workdir / f"{name}.log").read_text().splitlines() if ln.strip()]
    return KernelRun(rc, usage.ru_utime + usage.ru_stime, wall, lines[-1] if lines else "", out)


def _wait4(proc, timeout):
    if timeout is None:
        pid, status, usage = os.wait4(proc.pid, 0)
        proc.returncode = os.waitstatus_to_exitcode(status)
        return pid, status, usage
    deadline = time.monotonic() + timeout
    while True:
        pid, status, usage = os.wait4(proc.pid, os.WNOHANG)
        if pid:
            proc.returncode = os.waitstatus_to_exitcode(status)
            return pid, status, usage
        if time.monotonic() > deadline:
            raise subprocess.TimeoutExpired(proc.args, timeout)
        time.sleep(0.05)
