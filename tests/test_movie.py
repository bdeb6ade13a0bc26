"""workflow/scripts/movie.py: the colour fields against analytic motions, the force-chain
selection, the MP4 it writes (ffprobe: frames, size, duration), and its memory staying flat in
the number of frames."""
import json
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT / "workflow" / "scripts"))
sys.path.insert(0, str(Path(__file__).resolve().parent))
import movie  # noqa: E402
import synthetic  # noqa: E402
from run_frames import open_frames  # noqa: E402

needs_ffmpeg = pytest.mark.skipif(shutil.which("ffmpeg") is None or shutil.which("ffprobe") is None,
                                  reason="ffmpeg/ffprobe not installed (./install.sh --tests)")


def solid_body_run(path, omega_disks=0.3, omega_in=0.1, times=(0.0, 0.5, 1.0), spin=None, contacts=None):
    """Disks of a ring packing turning as a rigid body at omega_disks: v_t = omega_disks r."""
    cfg = synthetic.base_config(r_in=0.05, r_out=0.1, omega_in=omega_in)
    xy0, radius, species = synthetic.ring_packing(0.05, 0.1)
    r = np.hypot(xy0[:, 0], xy0[:, 1])
    th0 = np.arctan2(xy0[:, 1], xy0[:, 0])
    pos, vel, om = [], [], []
    for t in times:
        th = th0 + omega_disks * t
        pos.append(np.stack([r * np.cos(th), r * np.sin(th)], 1))
        vel.append(omega_disks * r[:, None] * np.stack([-np.sin(th), np.cos(th)], 1))
        om.append(np.full(r.size, 0.0) if spin is None else spin(r, radius))
    synthetic.write_run(path, np.asarray(times), np.array(pos), np.array(vel), np.array(om), radius, species, cfg,
                        contacts=contacts)
    return r, radius, cfg


def test_vt_field_is_the_rigid_rotation(tmp_path):
    r, _, cfg = solid_body_run(tmp_path / "run.h5", omega_disks=0.3, omega_in=0.1)
    with open_frames(tmp_path / "run.h5") as fr:
        for k in range(len(fr)):
            vt = movie.field_values(fr.frame(k), "vt", fr.run)
            np.testing.assert_allclose(vt, 0.3 * r / (0.1 * 0.05), rtol=1e-12)


def test_vt_field_is_signed_by_the_driving_ring(tmp_path):
    # the reversed run: the wheel turns clockwise and the disks with it, so v_t/(omega R) > 0
    r, _, _ = solid_body_run(tmp_path / "run.h5", omega_disks=-0.1, omega_in=-0.1)
    with open_frames(tmp_path / "run.h5") as fr:
        vt = movie.field_values(fr.frame(1), "vt", fr.run)
    np.testing.assert_allclose(vt, r / 0.05, rtol=1e-12)


def test_spin_field_is_one_for_rolling_on_the_wheel(tmp_path):
    # s = -omega_z d_small / (2 omega_in R_in): a disk rolling on the counter-clockwise wheel
    # without sliding turns clockwise at omega_z = -omega_in R_in / a (a = d_small / 2): s = +1
    d_small = synthetic.D_SMALL
    solid_body_run(tmp_path / "run.h5", spin=lambda r, a: np.full(r.size, -0.1 * 0.05 / (d_small / 2)))
    with open_frames(tmp_path / "run.h5") as fr:
        s = movie.field_values(fr.frame(0), "spin", fr.run)
    np.testing.assert_allclose(s, 1.0, rtol=1e-12)


def test_ring_angle_follows_the_ring(tmp_path):
    solid_body_run(tmp_path / "run.h5", omega_in=0.1, times=(0.0, 2.0, 4.0))
    with open_frames(tmp_path / "run.h5") as fr:
        assert fr.run.ring_angle("inner", 4.0) == pytest.approx(0.4)
        assert fr.run.ring_angle("outer", 4.0) == 0.0
        bumps = movie.bump_centres(fr.run.walls["inner"], 0.4)
        ang0 = fr.run.walls["inner"]["bump_angle0"]
        np.testing.assert_allclose(np.arctan2(bumps[:, 1], bumps[:, 0]) % (2 * np.pi), (ang0 + 0.4) % (2 * np.pi),
                                   atol=1e-12)
        np.testing.assert_allclose(np.hypot(bumps[:, 0], bumps[:, 1]), 0.05, rtol=1e-12)


def test_chains_are_the_contacts_above_the_mean_force(tmp_path):
    # four contacts of disk 0: with disk 1 (f 1), disk 2 (f 5), inner bump 3 (f 6), the outer ring (f 0.1);
    # <f> = 3: the chains are the contacts with disk 2 (centre to centre) and with bump 3 (centre to bump)
    n = np.array([[1.0, 0.0]] * 4)
    c = {"i": [0, 0, 0, 0], "kind": [0, 0, 3, 2], "j": [1, 2, 3, 0], "normal": n, "fn": [1.0, 5.0, 6.0, 0.1],
         "ft": [0, 0, 0, 0]}
    solid_body_run(tmp_path / "run.h5", times=(0.0,), contacts=[c])
    with open_frames(tmp_path / "run.h5") as fr:
        frame = fr.frame(0)
        bumps = {ring: movie.bump_centres(fr.run.walls[ring], 0.0) for ring in ("inner", "outer")}
        seg, rel = movie.chain_segments(frame, bumps)
    assert seg.shape == (2, 2, 2)
    np.testing.assert_allclose(rel, np.array([5.0, 6.0]) / (12.1 / 4), rtol=1e-6)
    np.testing.assert_allclose(seg[0], [frame.position[0], frame.position[2]])
    np.testing.assert_allclose(seg[1], [frame.position[0], bumps["inner"][3]])


def test_stress_field_is_the_analysis_stress(tmp_path):
    # two disks pressed together by f = 2 N along x: sigma_xx = -a f / (pi a^2) for each, the
    # normal stress -tr/2 = f / (2 pi a) > 0
    n = np.array([[1.0, 0.0]])
    c = {"i": [0], "kind": [0], "j": [1], "normal": n, "fn": [2.0], "ft": [0.0]}
    _, radius, _ = solid_body_run(tmp_path / "run.h5", times=(0.0,), contacts=[c])
    with open_frames(tmp_path / "run.h5") as fr:
        p = movie.field_values(fr.frame(0), "stress", fr.run)
    np.testing.assert_allclose(p[:2], 2.0 / (2 * np.pi * radius[:2]), rtol=1e-6)
    assert np.all(p[2:] == 0)


def ffprobe(path):
    out = subprocess.run(["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0", "-show_entries",
                          "stream=codec_name,width,height,nb_read_frames,duration,pix_fmt", "-of", "json", str(path)],
                         capture_output=True, text=True, check=True).stdout
    return json.loads(out)["streams"][0]


@needs_ffmpeg
def test_mp4_has_the_frames_asked_for(tmp_path):
    cfg = synthetic.base_config(r_in=0.05, r_out=0.1, omega_in=1.0)
    times = 0.05 * np.arange(40)
    synthetic.sheared_run(tmp_path / "run.h5", cfg, times, contacts=True)
    out = tmp_path / "m.mp4"
    png = tmp_path / "first.png"
    n, (w, h) = movie.render(tmp_path / "run.h5", out, field="vt", chains=True, every=3, fps=10, size=200,
                             frame_png=png)
    assert n == 14                             # snapshots 0, 3, ..., 39
    s = ffprobe(out)
    assert s["codec_name"] == "h264" and s["pix_fmt"] == "yuv420p"
    assert int(s["nb_read_frames"]) == 14
    assert (int(s["width"]), int(s["height"])) == (w, h) == (236, 200)
    assert float(s["duration"]) == pytest.approx(1.4)
    assert 5_000 < out.stat().st_size < 2_000_000
    assert not (tmp_path / "m.mp4.partial").exists()
    assert png.stat().st_size > 5_000
    # a time window and a frame cap
    n, _ = movie.render(tmp_path / "run.h5", out, every=1, start=0.5, end=1.0, size=200, max_frames=8)
    assert n == 8 and int(ffprobe(out)["nb_read_frames"]) == 8


@needs_ffmpeg
def test_memory_is_flat_in_the_number_of_frames(tmp_path):
    """The reader hands one snapshot at a time and each frame goes to ffmpeg when drawn, so the
    resident memory after the first frames does not grow with the frames rendered."""
    cfg = synthetic.base_config()       # the paper's cell: 2352 disks on the ring packing
    times = 0.1 * np.arange(120)
    synthetic.sheared_run(tmp_path / "run.h5", cfg, times)
    log = tmp_path / "rss.txt"
    n, _ = movie.render(tmp_path / "run.h5", tmp_path / "m.mp4", size=128, rss_log=log)
    rss = np.loadtxt(log)[:, 1]
    per_frame_bytes = 2352 * (2 + 2 + 1) * 8
    data_mb = per_frame_bytes * (n - 10) / 2**20
    growth = rss[-1] - rss[9]
    print(f"RSS after frame 10: {rss[9]:.1f} MB, after frame {n}: {rss[-1]:.1f} MB; "
          f"the {n - 10} frames in between read {data_mb:.1f} MB")
    assert data_mb > 8
    assert growth < 2.0


def test_window_picks_the_snapshot_meant():
    # snapshots fall on whole time steps: the one at "9.03" is at 9.02998 (dt = 4e-5)
    times = 6.28 + 0.05 * np.arange(60) - 1.712e-5
    idx = movie.select_frames(times, every=1, start=9.03, end=None, max_frames=1)
    assert idx.tolist() == [55]
    idx = movie.select_frames(times, every=2, start=6.28, end=6.58, max_frames=None)
    assert idx.tolist() == [0, 2, 4, 6]
