"""Fault tests of the kernel, done for real on build/bin/shearcell (docs/faults.md): SIGKILL at
random moments and --resume until done gives the uninterrupted file byte for byte; a full
filesystem (a small tmpfs, or a file-size limit) exits 5 naming the file and the OS reason,
leaves no result and the earlier results intact, and the run finishes later with --resume;
damaged results and checkpoints are refused by name; malformed configs exit 2; unstable runs
exit 3 and leave nothing. Each test prints the cases it tried and held."""
import json
import os
import random
import resource
import shutil
import signal
import subprocess
import time
from pathlib import Path

import pytest
from conftest import ROOT

KERNEL = ROOT / "build" / "bin" / "shearcell"
pytestmark = pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built (./install.sh)")

# A small sheared cell with spring history and contacts, checkpointing often.
CELL = {"species": [{"count": 140}, {"count": 20}],
        "walls": {"inner": {"radius": 0.05, "omega": 0.5}, "outer": {"radius": 0.09}},
        "contact": {"tangential_law": "spring", "alpha": 0.5},
        "bottom_friction": {"mu": 2e-5},
        "protocol": {"compression_rate": 0.02, "relax_time": 0.2, "shear_time": 2.0},
        "output": {"snapshots": {"start": 0.1, "interval": 0.05, "count": 38}, "contacts": True,
                   "observables_interval": 0.02, "checkpoint_interval": 0.15, "progress_interval": 1e6}}


def kernel(*args, timeout=600, **kw):
    return subprocess.run([str(KERNEL), *map(str, args)], capture_output=True, text=True, timeout=timeout, **kw)


def config(tmp_path, cfg=CELL, name="cell.json"):
    p = tmp_path / name
    p.write_text(json.dumps(cfg))
    return p


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    d = tmp_path_factory.mktemp("reference")
    cfg = config(d)
    t0 = time.monotonic()
    r = kernel("run", cfg, "-o", d / "ref.h5", "--quiet")
    assert r.returncode == 0, r.stderr
    return cfg, (d / "ref.h5").read_bytes(), time.monotonic() - t0


def report(name, tried, held):
    print(f"\n{name}: {held} of {tried} cases held")
    assert held == tried


def test_sigkill_at_random_moments_then_resume_gives_the_same_file(tmp_path, reference):
    cfg, ref, wall = reference
    rng = random.Random(10)
    tried = held = 0
    for case in range(24):
        out = tmp_path / f"k{case}.h5"
        kills, starts = 0, 0
        for attempt in range(30):
            # Resume when there is a checkpoint, else start; killed at a random moment up to the
            # whole run's wall time (some runs finish first, some are killed in the final write).
            args = ["run", cfg, "-o", out, "--quiet"] + (["--resume"] if out.with_name(out.name + ".ckpt").exists() else [])
            p = subprocess.Popen([str(KERNEL), *map(str, args)], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
            starts += 1
            try:
                p.wait(timeout=rng.uniform(0.05, 1.2) * wall if attempt < 4 else 600)
            except subprocess.TimeoutExpired:
                p.send_signal(signal.SIGKILL)
                p.wait()
                kills += 1
                # Nothing under the final name unless it is complete.
                if out.exists():
                    assert kernel("verify", out).returncode == 0
                continue
            assert p.returncode == 0, p.stderr.read()
            break
        tried += 1
        ok = out.read_bytes() == ref and not out.with_name(out.name + ".ckpt").exists()
        held += ok
        assert ok, f"case {case}: after {kills} kills the resumed file differs from the uninterrupted one"
        print(f"case {case}: {kills} SIGKILLs, {starts} starts, identical")
    report("SIGKILL + --resume", tried, held)


def test_sigterm_checkpoints_and_resume_is_exact(tmp_path, reference):
    cfg, ref, wall = reference
    out = tmp_path / "t.h5"
    p = subprocess.Popen([str(KERNEL), "run", cfg, "-o", out, "--quiet"], stderr=subprocess.PIPE, text=True)
    time.sleep(0.4 * wall)
    p.send_signal(signal.SIGTERM)
    assert p.wait(timeout=600) in (130, 0)
    if p.returncode == 130:
        assert "continue with --resume" in p.stderr.read()
        assert kernel("run", cfg, "-o", out, "--resume", "--quiet").returncode == 0
    assert out.read_bytes() == ref


def mount_tmpfs(path, kib):
    path.mkdir(exist_ok=True)
    return subprocess.run(["mount", "-t", "tmpfs", "-o", f"size={kib}k", "tmpfs", str(path)],
                          capture_output=True).returncode == 0


def test_a_full_filesystem_exits_5_and_loses_nothing(tmp_path, reference):
    cfg, ref, _ = reference
    mnt = tmp_path / "mnt"
    if os.geteuid() != 0 or not mount_tmpfs(mnt, 64):
        pytest.skip("needs root to mount a small tmpfs (the file-size-limit test covers the rest)")
    subprocess.run(["umount", str(mnt)], check=True)
    earlier = b"an earlier result" * 100
    tried = held = 0
    sizes = [16, 48, 96, 160, 256, 384, 512, 640, 768, 1024, 1536, 2048, 4096]
    for kib in sizes:
        assert mount_tmpfs(mnt, kib)
        try:
            (mnt / "earlier.h5").write_bytes(earlier)
            r = kernel("run", cfg, "-o", mnt / "out.h5", "--quiet")
            tried += 1
            if r.returncode == 0:
                ok = (mnt / "out.h5").read_bytes() == ref
            else:
                ok = (r.returncode == 5 and "No space left on device" in r.stderr and str(mnt) in r.stderr
                      and "Segmentation" not in r.stderr and not (mnt / "out.h5").exists()
                      and not (mnt / "out.h5.partial").exists())
                # What the failed run left (a checkpoint, perhaps) finishes elsewhere.
                if ok and (mnt / "out.h5.ckpt").exists():
                    big = tmp_path / f"big{kib}"
                    big.mkdir()
                    for f in mnt.glob("out.h5.ckpt*"):
                        shutil.copy(f, big / f.name)
                    r2 = kernel("run", cfg, "-o", big / "out.h5", "--resume", "--quiet")
                    ok = r2.returncode == 0 and (big / "out.h5").read_bytes() == ref
            ok = ok and (mnt / "earlier.h5").read_bytes() == earlier
            held += ok
            print(f"tmpfs {kib} KiB: exit {r.returncode} {r.stderr.strip()[:120]!r} {'held' if ok else 'FAILED'}")
        finally:
            subprocess.run(["umount", str(mnt)], check=True)
    report("full tmpfs", tried, held)


def test_a_file_size_limit_exits_5_naming_the_file(tmp_path, reference):
    cfg, ref, _ = reference
    tried = held = 0
    for limit in (1000, 20000, 60000, 150000, 300000, 10 ** 9):
        out = tmp_path / f"f{limit}.h5"

        def cap(n=limit):
            resource.setrlimit(resource.RLIMIT_FSIZE, (n, n))
        r = kernel("run", cfg, "-o", out, "--quiet", preexec_fn=cap)
        tried += 1
        if r.returncode == 0:
            ok = out.read_bytes() == ref
        else:
            ok = r.returncode == 5 and "File too large" in r.stderr and str(out) in r.stderr and not out.exists()
        held += ok
        print(f"RLIMIT_FSIZE {limit}: exit {r.returncode} {r.stderr.strip()[:120]!r}")
    report("file-size limit", tried, held)


def flip(path, at, bit=0x01):
    b = bytearray(path.read_bytes())
    b[at] ^= bit
    path.write_bytes(bytes(b))


def test_damaged_results_are_refused_by_name(tmp_path, reference):
    cfg, ref, _ = reference
    rng = random.Random(11)
    out = tmp_path / "r.h5"
    tried = held = 0
    cases = [("flip", rng.randrange(len(ref))) for _ in range(40)] + [("flip", k) for k in (0, 30, 100, 511, 512)]
    cases += [("truncate", n) for n in (0, 511, 512, len(ref) // 2, len(ref) - 1)] + [("extend", 1)]
    for kind, n in cases:
        if kind == "flip":
            out.write_bytes(ref)
            flip(out, n, 1 << (n % 8))
        elif kind == "truncate":
            out.write_bytes(ref[:n])
        else:
            out.write_bytes(ref + b"\0")
        r = kernel("verify", out)
        tried += 1
        ok = r.returncode == 4 and f"shearcell: {out}: " in r.stderr
        held += ok
        assert ok, (kind, n, r.returncode, r.stderr)
    out.write_bytes(ref)
    assert kernel("verify", out).returncode == 0
    report("damaged results", tried, held)


def test_damaged_checkpoints_are_refused_by_name_and_left_alone(tmp_path, reference):
    cfg, ref, wall = reference
    out = tmp_path / "c.h5"
    r = kernel("run", cfg, "-o", out, "--quiet", "--stop-at", "1.2")
    assert r.returncode == 130, r.stderr
    state, data = out.with_name("c.h5.ckpt"), out.with_name("c.h5.ckpt.data")
    good_state, good_data = state.read_bytes(), data.read_bytes()
    rng = random.Random(12)
    tried = held = 0
    cases = [(state, "flip", rng.randrange(len(good_state))) for _ in range(25)]
    cases += [(data, "flip", rng.randrange(len(good_data))) for _ in range(25)]
    cases += [(f, "truncate", n) for f, g in ((state, good_state), (data, good_data)) for n in (0, 100, len(g) // 2, len(g) - 1)]
    for f, kind, n in cases:
        state.write_bytes(good_state)
        data.write_bytes(good_data)
        if kind == "flip":
            flip(f, n, 1 << (n % 8))
        else:
            f.write_bytes(f.read_bytes()[:n])
        damaged = f.read_bytes()
        r = kernel("run", cfg, "-o", out, "--resume", "--quiet")
        tried += 1
        ok = (r.returncode == 4 and f"{f}: " in r.stderr and not out.exists() and f.read_bytes() == damaged
              and kernel("verify", state).returncode == 4)
        held += ok
        assert ok, (f.name, kind, n, r.returncode, r.stderr)
    # --resume-or-start: says why and starts afresh, to the same file.
    flip(data, len(good_data) // 3)
    r = kernel("run", cfg, "-o", out, "--resume-or-start", "--quiet")
    assert r.returncode == 0 and "not resuming" in r.stderr and str(data) in r.stderr
    assert out.read_bytes() == ref
    report("damaged checkpoints", tried, held)


@pytest.mark.parametrize("text, says", [
    ("DEEP", "nested deeper than 64 levels"),  # 120 000 levels, made in the test (not in the test id)
    ('{"seed": 1} {"seed": 2}', "line 1, column 13"),
    ('{"fill": {"phi": 1e999}}', "fill.phi: number out of range"),
    ('{"seed": 1, "seed": 2}', "seed: duplicate key"),
    ('{"seed": 18446744073709551616}', "seed"),
    ("", "not valid JSON"),
], ids=["deep", "trailing", "1e999", "duplicate", "beyond-uint64", "empty"])
def test_malformed_configs_exit_2_naming_the_key_or_position(tmp_path, text, says):
    p = tmp_path / "bad.json"
    p.write_text("[" * 120000 + "]" * 120000 if text == "DEEP" else text)
    for cmd in (["validate", p], ["run", p, "-o", tmp_path / "x.h5"]):
        r = kernel(*cmd)
        assert r.returncode == 2 and says in r.stderr and str(p) in r.stderr, (cmd[0], r.returncode, r.stderr[-300:])
        assert not (tmp_path / "x.h5").exists()


def test_a_directory_as_config_exits_2(tmp_path):
    r = kernel("validate", tmp_path)
    assert r.returncode == 2 and f"{tmp_path}: cannot read: is a directory" in r.stderr


def two_disks(v, radius=0.00371, time_=2e-3):
    x = radius + 5e-4
    return {"scene": "particles", "contact": {"e_n": 0.5, "tangential_law": "none"},
            "particles": [{"position": [-x, 0], "velocity": [v, 0], "radius": radius},
                          {"position": [x, 0], "velocity": [-v, 0], "radius": radius}],
            "protocol": {"shear_time": time_},
            "output": {"snapshots": {"start": 0, "interval": 1e-4, "count": 10}, "observables_interval": 1e-4}}


@pytest.mark.parametrize("cfg, says", [
    (two_disks(1000.0), "more than half the overlap bound"),   # they passed through each other, exit 0
], ids=["tunnelling"])
def test_unphysical_runs_exit_3_and_leave_nothing(tmp_path, cfg, says):
    p = config(tmp_path, cfg)
    out = tmp_path / "u.h5"
    r = kernel("run", p, "-o", out, "--quiet")
    assert r.returncode == 3 and says in r.stderr, (r.returncode, r.stderr)
    assert not any(tmp_path.glob("u.h5*"))
