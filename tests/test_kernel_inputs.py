"""The kernel refuses what it cannot do, before any step and without harm (docs/faults.md):
outputs that would destroy something (a device node, a directory, the config itself, a
missing or read-only directory), configs whose derived integers overflow or whose geometry
cannot be built, inputs that would block (a FIFO without a writer), malformed options; and a
closed progress pipe neither stops nor loses a run. Each writer of the kernel (run -o, export)
is probed; every special file is made in a temp dir. Each test prints the cases it held."""
import json
import os
import signal
import stat
import subprocess
import time
from pathlib import Path

import pytest
from conftest import ROOT

KERNEL = ROOT / "build" / "bin" / "shearcell"
pytestmark = pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built (./install.sh)")

# A small cell that runs in about a second.
SMALL = {"walls": {"inner": {"radius": 0.05, "omega": 1.0}, "outer": {"radius": 0.10}},
         "protocol": {"compression_rate": 0.05, "relax_time": 0.2, "shear_revolutions": 0.3},
         "fill": {"phi": 0.811},
         "output": {"snapshots": {"start": 0.5, "interval": 0.5, "count": 3}, "progress_interval": 1e6}}


def kernel(*args, timeout=120, **kw):
    return subprocess.run([str(KERNEL), *map(str, args)], capture_output=True, text=True, timeout=timeout, **kw)


def write(path, cfg):
    path.write_text(json.dumps(cfg))
    return path


def patched(**sections):
    cfg = json.loads(json.dumps(SMALL))
    for dotted, value in sections.items():
        node = cfg
        *head, last = dotted.split("__")
        for k in head:
            node = node.setdefault(k, {})
        node[last] = value
    return cfg


def report(name, tried, held):
    print(f"\n{name}: {held} of {tried} cases held")
    assert held == tried


def test_outputs_that_would_destroy_are_refused_before_any_step(tmp_path):
    cfg = write(tmp_path / "cell.json", SMALL)
    fifo = tmp_path / "fifo"
    os.mkfifo(fifo)
    (tmp_path / "dir").mkdir()
    ro = tmp_path / "ro"
    ro.mkdir()
    ro.chmod(0o500)
    (tmp_path / "busy.h5.partial").mkdir()   # a companion that is not a file
    cases = {
        "/dev/null": "is a device", "/dev/full": "is a device", str(fifo): "is a FIFO",
        str(tmp_path / "dir"): "is a directory", str(tmp_path / "dir") + "/": "names a directory",
        str(cfg): "is the input", str(tmp_path / "missing" / "out.h5"): "its directory",
        str(tmp_path / "busy.h5"): "companion",
    }
    if os.geteuid() != 0:   # root writes into a read-only directory
        cases[str(ro / "out.h5")] = "not writable"
    held = 0
    for out, says in cases.items():
        t0 = time.monotonic()
        r = kernel("run", cfg, "-o", out, timeout=30)
        fast = time.monotonic() - t0 < 5
        ok = r.returncode == 2 and says in r.stderr and "-o" in r.stderr and fast
        ok = ok and not Path(out + ".partial").is_file() and not (tmp_path / "cell.json.partial").exists()
        held += ok
        if not ok:
            print(out, r.returncode, r.stderr[-300:])
    assert json.loads(cfg.read_text()) == SMALL           # the config is untouched
    assert stat.S_ISCHR(os.stat("/dev/null").st_mode)
    report("run -o", len(cases), held)


def test_export_refuses_the_same_outputs_and_writes_whole_files(tmp_path):
    cfg = write(tmp_path / "cell.json", SMALL)
    run = tmp_path / "run.h5"
    assert kernel("run", cfg, "-o", run, "--quiet").returncode == 0
    before = run.read_bytes()
    held = tried = 0
    for option in ("--lammps", "--dump", "--forces"):
        for out, says in (("/dev/null", "is a device"), (str(run), "is the input"), (str(tmp_path), "is a directory"),
                          (str(tmp_path / "no" / "x"), "its directory")):
            tried += 1
            r = kernel("export", run, option, out)
            ok = r.returncode == 2 and says in r.stderr and option in r.stderr
            held += ok
            if not ok:
                print(option, out, r.returncode, r.stderr[-300:])
    assert run.read_bytes() == before
    # a good export leaves only its files, no .partial
    r = kernel("export", run, "--lammps", tmp_path / "d.data", "--dump", tmp_path / "d.dump", "--forces", tmp_path / "f.txt")
    assert r.returncode == 0, r.stderr
    assert (tmp_path / "d.data").stat().st_size > 0 and not list(tmp_path.glob("*.partial"))
    r = kernel("export", run, "--lammps", tmp_path / "same", "--dump", tmp_path / "same")
    assert r.returncode == 2 and "same file" in r.stderr
    report("export", tried, held)


# configs that validated once and then could not run: each must now be refused by validate,
# naming the key it comes from, in well under a second
UNRUNNABLE = [
    (patched(contact={"k_n": 1e300}), "numerics.dt"),                      # steps overflow
    (patched(numerics={"dt": 1e-300}), "numerics.dt"),
    (patched(species=[{"diameter": 1e-9, "weight": 1e-20}, {"diameter": 1.2e-9, "weight": 2e-20}],
             contact={"gamma_n": 1e-30}), "fill.phi"),                     # disk count overflow
    (patched(walls__inner__bump_radius=10.0, walls__inner__bump_offset=0.0), "walls.inner.bump_radius"),
    (patched(walls__outer__bump_spacing=1e-8), "walls.outer.bump_spacing"),
    (patched(walls__outer__radius=1e7, walls__outer__bump_radius=0.0, fill={}), "walls.outer.radius"),  # 10^19 sites
    (patched(output__snapshots__count=2147483647), "output.snapshots"),
]


@pytest.mark.parametrize("cfg,key", UNRUNNABLE, ids=[k for _, k in UNRUNNABLE])
def test_configs_that_cannot_run_are_refused_by_validate(tmp_path, cfg, key):
    path = write(tmp_path / "bad.json", cfg)
    t0 = time.monotonic()
    v = kernel("validate", path, timeout=30)
    assert v.returncode == 2 and key in v.stderr, v.stdout[-500:] + v.stderr
    r = kernel("run", path, "-o", tmp_path / "out.h5", timeout=30)
    assert r.returncode == 2 and key in r.stderr and not (tmp_path / "out.h5").exists()
    assert time.monotonic() - t0 < 10


def test_validate_output_validates_again_to_the_same_config(tmp_path):
    """validate's printed resolved config (with `derived`) is a config: over the examples and
    the fuzzers' regression inputs, every one that validates validates again, and resolves to
    the same keys."""
    inputs = sorted((ROOT / "examples").glob("*.json")) + sorted(
        p for p in (ROOT / "kernel/tests/fuzz_regressions/config").iterdir() if p.name != "README.md")
    tried = held = 0
    for src in inputs:
        first = kernel("validate", src)
        if first.returncode != 0:
            continue
        tried += 1
        again_in = tmp_path / f"{src.name}.printed.json"
        again_in.write_text(first.stdout)
        again = kernel("validate", again_in)
        strip = lambda j: {k: v for k, v in j.items() if k != "derived"}  # noqa: E731
        ok = again.returncode == 0 and strip(json.loads(again.stdout)) == strip(json.loads(first.stdout))
        ok = ok and 1 <= json.loads(again.stdout)["derived"]["steps"] <= 2 ** 53
        held += ok
        if not ok:
            print(src, again.returncode, again.stderr[-300:])
    assert tried >= 3
    report("validate round trip", tried, held)


def test_a_stale_derived_block_is_refused(tmp_path):
    out = kernel("validate", write(tmp_path / "a.json", SMALL)).stdout
    other = json.loads(out)
    other["contact"]["k_n"] = 2 * other["contact"]["k_n"]
    other.pop("numerics")   # dt follows k_n again
    r = kernel("validate", write(tmp_path / "b.json", other))
    assert r.returncode == 2 and "derived" in r.stderr


def test_inputs_that_would_block_do_not(tmp_path):
    fifo = tmp_path / "config.fifo"
    os.mkfifo(fifo)
    tried = held = 0
    for args, rc in ((("validate", fifo), 2), (("run", fifo, "-o", tmp_path / "x.h5"), 2), (("verify", fifo), 4),
                     (("export", fifo, "--dump", tmp_path / "x.dump"), 2), (("bench", "--state", fifo), None)):
        tried += 1
        try:
            r = kernel(*args, timeout=10)
        except subprocess.TimeoutExpired:
            print(args, "blocked")
            continue
        ok = (r.returncode == rc if rc is not None else r.returncode != 0) and "regular file" in r.stderr
        held += ok
        if not ok:
            print(args, r.returncode, r.stderr[-300:])
    report("FIFO inputs", tried, held)


@pytest.mark.parametrize("args,says", [
    (["run", "CFG", "-o", "OUT", "--stop-at", "abc"], "--stop-at"),
    (["run", "CFG", "-o", "OUT", "--stop-at", "1s"], "--stop-at"),
    (["bench", "--steps", "10x"], "--steps"),
    (["bench", "--repeat", "two"], "--repeat"),
    (["bench", "--warm", ""], "--warm"),
])
def test_malformed_numbers_on_the_command_line_exit_2(tmp_path, args, says):
    cfg = write(tmp_path / "cell.json", SMALL)
    args = [str(cfg) if a == "CFG" else str(tmp_path / "o.h5") if a == "OUT" else a for a in args]
    r = kernel(*args, timeout=30)
    assert r.returncode == 2 and says in r.stderr and not (tmp_path / "o.h5").exists()


def test_a_closed_progress_pipe_neither_stops_nor_loses_the_run(tmp_path):
    cfg = write(tmp_path / "cell.json", patched(output__progress_interval=0.01))
    out = tmp_path / "out.h5"
    p = subprocess.Popen([str(KERNEL), "run", str(cfg), "-o", str(out)], stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE)
    p.stderr.read(1)      # the first progress byte, then the reader goes away
    p.stderr.close()
    assert p.wait(timeout=120) == 0
    assert kernel("verify", out).returncode == 0


def test_a_signal_while_the_scene_is_built_exits_130_and_writes_nothing(tmp_path):
    # a cell large enough that building it takes a while: 10^6 disks
    big = patched(walls__outer__radius=4.0, output__snapshots__count=0)
    cfg = write(tmp_path / "big.json", big)
    out = tmp_path / "big.h5"
    p = subprocess.Popen([str(KERNEL), "run", str(cfg), "-o", str(out)], stdout=subprocess.DEVNULL,
                         stderr=subprocess.PIPE, text=True)
    time.sleep(0.3)
    p.send_signal(signal.SIGTERM)
    _, err = p.communicate(timeout=120)
    assert p.returncode == 130, err[-500:]
    assert not out.exists() and not Path(str(out) + ".partial").exists()


@pytest.mark.parametrize("cmd", ["run", "validate", "verify", "bench", "schema", "export"])
def test_every_subcommand_answers_help(cmd):
    r = kernel(cmd, "--help")
    assert r.returncode == 0 and r.stdout.startswith(f"usage: shearcell {cmd}"), r.stdout[:200] + r.stderr


def test_version_names_the_revision_and_the_build():
    r = kernel("--version")
    assert r.returncode == 0
    assert r.stdout.startswith("shearcell ") and "(Release" in r.stdout or "(Debug" in r.stdout
