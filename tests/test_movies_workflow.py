"""The `movies` and `viewers` targets of the workflow (workflow/rules/movies.smk).

With tests/fake_kernel.py (seconds): the movie names resolve to runs, each MP4 has the frames
the config asks for (ffprobe), each run gets its two XDMF sidecars, and a bad movie entry is
refused by name. With the real kernel (marker smoke): the smoke profile's short movies, and the
ring angle the movie shows against the kernel's own /observables/inner_ring_angle.
"""
import json
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml
from conftest import ROOT, snakemake

sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
from run_frames import open_frames  # noqa: E402

pytestmark = pytest.mark.skipif(shutil.which("ffprobe") is None, reason="ffmpeg not installed (./install.sh --tests)")


def frames_of(mp4):
    out = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                          "stream=nb_read_frames,width,height", "-of", "json", str(mp4)],
                         capture_output=True, text=True, check=True).stdout
    s = json.loads(out)["streams"][0]
    return int(s["nb_read_frames"]), int(s["width"]), int(s["height"])


def movie_runs(workdir, dry_stdout):
    """movie name -> run id, from the dry run's job list."""
    found = {}
    for block in dry_stdout.split("\n\n"):
        if "rule movie:" in block:
            name = re.search(r"wildcards: movie=(\S+)", block).group(1)
            rid = re.search(r"input: results/runs/([0-9a-f]{12}-s[0-9]+)/run\.h5", block).group(1)
            found[name] = rid
    return found


def test_movies_with_the_fake_kernel(workdir):
    (workdir / "movies.yaml").write_text(yaml.safe_dump(
        {"movies": {"max_frames": 9, "size": 200, "runs": ["reference", "reversed", {"run": "mu=0.05", "field": "spin",
                                                                                      "chains": False}]}}))
    args = ["--cores", "2", "--configfile", "config/smoke.yaml", "movies.yaml",
            "--config", "kernel_bin=tests/fake_kernel.py"]
    dry = snakemake(["movies", "-n", *args], workdir)
    assert dry.returncode == 0, dry.stderr[-3000:]
    runs = movie_runs(workdir, dry.stdout)
    assert set(runs) == {"reference", "reversed", "mu-0.05"}
    assert len(set(runs.values())) == 3
    targets = ["movies"] + [f"results/runs/{rid}/run.xdmf" for rid in runs.values()]
    res = snakemake([*targets, *args], workdir)
    assert res.returncode == 0, res.stderr[-4000:]
    smoke = yaml.safe_load((ROOT / "config/smoke.yaml").read_text())
    every = smoke["movies"]["every"]
    for name, schedule in (("reference", "long"), ("reversed", "long"), ("mu-0.05", "short")):
        count = smoke["schedules"][schedule]["snapshots"]["count"]
        want = min(9, -(-count // every))        # the first of every `every`, at most max_frames
        n, w, h = frames_of(workdir / f"results/movies/{name}.mp4")
        assert (n, h) == (want, 200) and w % 2 == 0, (name, n, w, h)
        assert f"100% {want}/{want} frames" in (workdir / f"logs/movies/{name}.log").read_text()
    for rid in runs.values():
        text = (workdir / f"results/runs/{rid}/run.xdmf2").read_text()
        assert "run.h5:/particles/disks/position/value" in text
    # a movie of a run the config does not have is refused, naming the entry
    (workdir / "bad.yaml").write_text("movies:\n  runs: [mu=0.3]\n")
    bad = snakemake(["movies", "-n", "--cores", "1", "--configfile", "config/smoke.yaml", "bad.yaml"], workdir)
    assert bad.returncode != 0 and "movies.runs: 'mu=0.3'" in bad.stderr + bad.stdout


@pytest.mark.smoke
def test_smoke_movies_with_the_kernel(workdir):
    kernel = ROOT / "build" / "bin" / "shearcell"
    if not kernel.exists():
        pytest.skip("build/bin/shearcell not built (./install.sh)")
    args = ["--cores", "2", "--configfile", "config/smoke.yaml", "--config", f"kernel_bin={kernel}"]
    res = snakemake(["movies", *args], workdir, timeout=1800)
    assert res.returncode == 0, res.stderr[-4000:]
    cfg = yaml.safe_load((ROOT / "config/smoke.yaml").read_text())
    every = cfg["movies"]["every"]
    count = cfg["schedules"]["long"]["snapshots"]["count"]
    for name in ("reference", "reversed"):
        mp4 = workdir / f"results/movies/{name}.mp4"
        n, w, h = frames_of(mp4)
        assert n == -(-count // every) and h == cfg["movies"]["size"], (name, n, w, h)
        assert 20_000 < mp4.stat().st_size < 20_000_000
    # the angle the movie writes in its corner is the kernel's ring angle
    for h5 in (workdir / "results/runs").glob("*/run.h5"):
        with open_frames(h5) as fr:
            run = fr.run
        import h5py
        with h5py.File(h5, "r") as f:
            t = f["observables/inner_ring_angle/time"][()] - run.measured_start
            a = f["observables/inner_ring_angle/value"][()]
        shear = t >= 0
        np.testing.assert_allclose([run.ring_angle("inner", x) for x in t[shear]], a[shear], atol=1e-9)
