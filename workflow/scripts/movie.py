#!/usr/bin/python3
"""Render a run's snapshots as an MP4: the cell seen from above, every disk to scale.

    movie.py RUN.h5 OUT.mp4 [--field vt|spin|stress] [--chains] [--every K] [--start T] [--end T]
                            [--fps 25] [--size 720] [--crf 23] [--max-frames N]

Each frame is drawn by matplotlib (Agg) and streamed as raw RGBA into Debian's ffmpeg
(libx264, yuv420p), one frame at a time: a frame's arrays are read from the run file when it is
drawn and dropped after, so the memory stays flat in the number of frames
(docs/viewing.md has the measurement). A progress bar goes to stderr.

Fields (docs/data-format.md section 2 conventions):
  vt      v_t / (omega R) of the driving ring (signed, so the reversed run is positive at the wheel)
  spin    s = -omega_z d_small / (2 omega R)  (s = +1: rolling without sliding on the wheel)
  stress  per-disk mean normal stress -tr(sigma)/2, N m-1 (needs output.contacts)
--chains draws every contact with f_n > <f_n> (the mean over the frame's contacts) as a line
from the disk's centre to its partner's (disk or bump) or to the contact point (smooth ring),
its width proportional to f_n / <f_n>.
"""
import argparse
import math
import os
import subprocess
import sys
import time
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.colors as mcolors  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.collections import EllipseCollection, LineCollection  # noqa: E402
from matplotlib.patches import Circle  # noqa: E402

sys.path.insert(0, str(Path(__file__).resolve().parent))
sys.path.insert(1, str(Path(__file__).resolve().parents[2]))
from run_frames import open_frames  # noqa: E402

FIELDS = {
    "vt": dict(label=r"$v_t / (\omega R)$", cmap="RdBu_r", scale="symlog", vmin=-1.0, vmax=1.0, linthresh=1e-3),
    "spin": dict(label=r"spin $s = -\omega_z d / (2 \omega R)$", cmap="PuOr_r", scale="symlog", vmin=-1.0,
                 vmax=1.0, linthresh=1e-2),
    "stress": dict(label=r"normal stress $-\mathrm{tr}\,\sigma/2$ (N m$^{-1}$)", cmap="magma_r", scale="linear",
                   vmin=0.0, vmax=None, linthresh=None),
}


class Progress:
    """A progress bar on stderr: redrawn in place on a terminal, a line per 10% in a log file."""

    def __init__(self, total, label, stream=sys.stderr):
        self.total, self.label, self.stream = max(total, 1), label, stream
        self.tty = stream.isatty()
        self.t0 = time.monotonic()
        self.next_pct = 0

    def update(self, done):
        pct = 100 * done // self.total
        if not self.tty and pct < self.next_pct and done != self.total:
            return
        self.next_pct = pct - pct % 10 + 10
        dt = time.monotonic() - self.t0
        rate = done / dt if dt > 0 else 0.0
        eta = (self.total - done) / rate if rate > 0 else float("nan")
        width = 30
        bar = "#" * (width * done // self.total) + "-" * (width - width * done // self.total)
        line = (f"{self.label} [{bar}] {pct:3d}% {done}/{self.total} frames, {rate:.1f} frames/s, "
                f"eta {eta:.0f} s" if math.isfinite(eta) else f"{self.label} [{bar}] {pct:3d}% {done}/{self.total}")
        self.stream.write(("\r" + line) if self.tty else (line + "\n"))
        if self.tty and done == self.total:
            self.stream.write("\n")
        self.stream.flush()


def make_norm(spec, vmin, vmax):
    if spec["scale"] == "symlog":
        return mcolors.SymLogNorm(linthresh=spec["linthresh"], vmin=vmin, vmax=vmax, base=10)
    if spec["scale"] == "log":
        return mcolors.LogNorm(vmin=vmin, vmax=vmax)
    return mcolors.Normalize(vmin=vmin, vmax=vmax)


def bump_centres(ring, angle):
    """Centres [B, 2] of a ring's bumps when the ring has turned by `angle` (rad)."""
    a = ring["bump_angle0"] + angle
    rc = ring["radius"] + ring["bump_offset"]
    return np.stack([rc * np.cos(a), rc * np.sin(a)], axis=1)


def chain_segments(frame, bumps, threshold_factor=1.0):
    """Segments [K, 2, 2] and f_n/<f_n> [K] of the contacts with f_n > threshold_factor <f_n>."""
    c = frame.contacts
    if c is None or c.fn.size == 0:
        return np.zeros((0, 2, 2)), np.zeros(0)
    mean = c.fn.mean()
    keep = c.fn > threshold_factor * mean
    i, kind, j, n = c.i[keep], c.kind[keep], c.j[keep], c.normal[keep]
    start = frame.position[i]
    end = start + frame.radius[i, None] * n          # smooth ring: the contact point
    disk = c.is_kind("disk", keep)
    end[disk] = frame.position[j[disk]]
    for ring in ("inner", "outer"):
        sel = c.is_kind(f"{ring}_bump", keep)
        if sel.any():
            end[sel] = bumps[ring][j[sel]]
    return np.stack([start, end], axis=1), c.fn[keep] / mean


def field_values(frame, field, run):
    if field == "vt":
        x, y = frame.position[:, 0], frame.position[:, 1]
        r = np.hypot(x, y)
        vt = (x * frame.velocity[:, 1] - y * frame.velocity[:, 0]) / r
        return vt / run.wall_speed
    if field == "spin":
        return -frame.omega * run.geometry.d_small / (2.0 * run.wall_speed)
    if field == "stress":
        if frame.contacts is None:
            raise SystemExit("movie: --field stress needs a run with contacts (output.contacts: true)")
        return frame.normal_stress()
    raise SystemExit(f"movie: unknown field {field!r} (choose from {sorted(FIELDS)})")


def select_frames(times, every, start, end, max_frames):
    """Indices of the snapshots to film. start/end pick by time with half a snapshot interval
    of slack: snapshots fall on whole time steps, so the one meant by 9.03 may be at 9.02998."""
    idx = np.arange(times.size)
    slack = 0.5 * float(np.median(np.diff(times))) if times.size > 1 else 1e-9
    if start is not None:
        idx = idx[times[idx] >= start - slack]
    if end is not None:
        idx = idx[times[idx] <= end + slack]
    idx = idx[::max(1, every)]
    if max_frames:
        idx = idx[:max_frames]
    return idx


class CellArtist:
    """The figure and its artists, created once; each frame only updates their data."""

    def __init__(self, run, field, chains, size_px, vmin, vmax):
        spec = FIELDS[field]
        self.run, self.field, self.chains = run, field, chains
        dpi = 100
        h = size_px
        w = int(round(size_px * 1.18 / 2)) * 2     # room for the colour bar; even for yuv420p
        self.fig = plt.figure(figsize=(w / dpi, h / dpi), dpi=dpi)
        self.ax = self.fig.add_axes([0.01, 0.01, 0.98 * h / w, 0.98])
        cax = self.fig.add_axes([0.02 + 0.98 * h / w, 0.15, 0.025, 0.7])
        R = run.geometry.r_out + 2 * run.walls["outer"]["bump_radius"] + 0.02 * run.geometry.r_out
        self.ax.set_xlim(-R, R)
        self.ax.set_ylim(-R, R)
        self.ax.set_aspect("equal")
        self.ax.set_axis_off()
        self.ax.add_patch(Circle((0, 0), run.geometry.r_in, facecolor="0.85", edgecolor="0.3", lw=0.8, zorder=1))
        self.ax.add_patch(Circle((0, 0), run.geometry.r_out, fill=False, edgecolor="0.3", lw=0.8, zorder=1))
        (self.marker,) = self.ax.plot([0, run.geometry.r_in], [0, 0], color="0.3", lw=1.0, zorder=2)
        self.norm = make_norm(spec, vmin, vmax)
        d = 2 * run.radius
        self.disks = EllipseCollection(d, d, np.zeros_like(d), units="xy", offsets=np.zeros((d.size, 2)),
                                       offset_transform=self.ax.transData, cmap=spec["cmap"], norm=self.norm,
                                       edgecolors="0.2", linewidths=0.15, zorder=3)
        self.disks.set_array(np.zeros(d.size))
        self.ax.add_collection(self.disks)
        self.bumps = {}
        for ring in ("inner", "outer"):
            wall = run.walls[ring]
            b = np.full(len(wall["bump_angle0"]), 2 * wall["bump_radius"])
            coll = EllipseCollection(b, b, np.zeros_like(b), units="xy", offsets=bump_centres(wall, 0.0),
                                     offset_transform=self.ax.transData, facecolors="0.45", edgecolors="none",
                                     zorder=2)
            self.ax.add_collection(coll)
            self.bumps[ring] = coll
        # black over the v_t and spin maps; green over the stress map, whose top end is black
        self.lines = LineCollection([], colors="#00b000" if field == "stress" else "k", zorder=4, capstyle="round")
        if chains:
            self.ax.add_collection(self.lines)
        cb = self.fig.colorbar(self.disks, cax=cax, extend="both")
        cb.set_label(spec["label"])
        self.text = self.ax.text(0.01, 0.99, "", transform=self.ax.transAxes, va="top", ha="left",
                                 family="monospace", fontsize=9, zorder=5,
                                 bbox=dict(facecolor="white", alpha=0.85, edgecolor="none", pad=1.5))
        self.ax.text(0.99, 0.99, run.title, transform=self.ax.transAxes, va="top", ha="right", fontsize=8,
                     zorder=5)
        self.fig.canvas.draw()
        self.width, self.height = self.fig.canvas.get_width_height()
        # the disks' outline and the chain width scale with the frame size
        self.lw_scale = size_px / 720

    def draw(self, frame):
        run = self.run
        self.disks.set_offsets(frame.position)
        self.disks.set_array(field_values(frame, self.field, run))
        centres = {}
        for ring in ("inner", "outer"):
            angle = run.ring_angle(ring, frame.time)
            centres[ring] = bump_centres(run.walls[ring], angle)
            self.bumps[ring].set_offsets(centres[ring])
        a = run.ring_angle("inner", frame.time)
        self.marker.set_data([0, run.geometry.r_in * math.cos(a)], [0, run.geometry.r_in * math.sin(a)])
        if self.chains:
            seg, rel = chain_segments(frame, centres)
            self.lines.set_segments(seg)
            self.lines.set_linewidths(np.clip(0.6 * rel, 0.5, 4.0) * self.lw_scale)
        drive = run.drive_ring
        ang = run.ring_angle(drive, frame.time)
        self.text.set_text(f"t = {frame.time:8.2f} s after shear start\n"
                           f"{drive} ring: {math.degrees(ang) % 360:6.1f} deg ({ang / (2 * math.pi):+.2f} rev)")
        self.fig.canvas.draw()
        return self.fig.canvas.buffer_rgba()


def auto_range(frames, field, run, idx, spec):
    """Colour range: the field's own unless it has none (stress: 0 .. the 99th percentile of a few frames)."""
    vmin, vmax = spec["vmin"], spec["vmax"]
    if vmax is None:
        sample = idx[np.linspace(0, idx.size - 1, min(idx.size, 8)).astype(int)]
        vals = np.concatenate([field_values(frames.frame(k), field, run) for k in sample])
        vmax = float(np.percentile(vals, 99)) or 1.0
    return vmin, vmax


def ffmpeg_command(width, height, fps, crf, out):
    return ["ffmpeg", "-hide_banner", "-loglevel", "error", "-nostdin", "-y",
            "-f", "rawvideo", "-pix_fmt", "rgba", "-s", f"{width}x{height}", "-r", str(fps), "-i", "pipe:0",
            "-an", "-c:v", "libx264", "-preset", "medium", "-crf", str(crf), "-pix_fmt", "yuv420p",
            "-threads", "1", "-movflags", "+faststart", "-f", "mp4", str(out)]


def write_png(artist, path):
    """The current frame as a small PNG (256 colours: the README's gallery keeps images small)."""
    from PIL import Image

    img = Image.frombuffer("RGBA", (artist.width, artist.height), bytes(artist.fig.canvas.buffer_rgba()))
    img.convert("RGB").quantize(256, dither=Image.Dither.NONE).save(path, optimize=True)


def rss_mb():
    """Resident memory of this process (MB), from /proc/self/statm."""
    with open("/proc/self/statm") as fh:
        return int(fh.read().split()[1]) * os.sysconf("SC_PAGE_SIZE") / 2**20


def render(run_path, out, field="vt", chains=False, every=1, start=None, end=None, fps=25, size=720, crf=23,
           max_frames=None, vmin=None, vmax=None, title=None, frame_png=None, rss_log=None):
    out = Path(out)
    frames = open_frames(run_path, title=title)
    with frames:
        run = frames.run
        idx = select_frames(run.time, every, start, end, max_frames)
        if idx.size == 0:
            raise SystemExit(f"movie: no snapshot of {run_path} in the window start={start}, end={end}")
        if chains and not run.has_contacts:
            raise SystemExit(f"movie: --chains needs contacts, and {run_path} has none (output.contacts: false)")
        spec = FIELDS[field]
        lo, hi = auto_range(frames, field, run, idx, spec)
        artist = CellArtist(run, field, chains, size, lo if vmin is None else vmin, hi if vmax is None else vmax)
        partial = out.with_name(out.name + ".partial")
        out.parent.mkdir(parents=True, exist_ok=True)
        cmd = ffmpeg_command(artist.width, artist.height, fps, crf, partial)
        proc = subprocess.Popen(cmd, stdin=subprocess.PIPE)
        bar = Progress(idx.size, f"{out.name}")
        rss = open(rss_log, "w") if rss_log else None
        try:
            for n, k in enumerate(idx, 1):
                proc.stdin.write(artist.draw(frames.frame(int(k))))
                if n == 1 and frame_png:
                    write_png(artist, frame_png)
                if rss:
                    rss.write(f"{n} {rss_mb():.2f}\n")
                bar.update(n)
            proc.stdin.close()
            rc = proc.wait()
        except BaseException:
            proc.kill()
            proc.wait()
            partial.unlink(missing_ok=True)
            raise
        finally:
            if rss:
                rss.close()
        plt.close(artist.fig)
    if rc != 0:
        partial.unlink(missing_ok=True)
        raise SystemExit(f"movie: ffmpeg exited with {rc} writing {out}")
    os.replace(partial, out)
    return idx.size, (artist.width, artist.height)


def main(argv=None):
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("run", help="run.h5 (H5MD, docs/data-format.md)")
    p.add_argument("out", help="the MP4 to write (written as OUT.partial, renamed when complete)")
    p.add_argument("--field", choices=sorted(FIELDS), default="vt")
    p.add_argument("--chains", action="store_true", help="draw the contacts with f_n > <f_n>")
    p.add_argument("--every", type=int, default=1, help="every K-th snapshot")
    p.add_argument("--start", type=float, help="first snapshot time, s after the start of shear")
    p.add_argument("--end", type=float, help="last snapshot time, s after the start of shear")
    p.add_argument("--max-frames", type=int)
    p.add_argument("--fps", type=float, default=25)
    p.add_argument("--size", type=int, default=720, help="frame height in pixels")
    p.add_argument("--crf", type=int, default=23, help="x264 quality (lower: better, larger)")
    p.add_argument("--vmin", type=float)
    p.add_argument("--vmax", type=float)
    p.add_argument("--title", help="text in the top right corner (default: the run's id and the file name)")
    p.add_argument("--frame-png", help="also write the first frame as this PNG (the README's still)")
    p.add_argument("--rss-log", help="write 'frame RSS_MB' per frame to this file (the memory measurement)")
    a = p.parse_args(argv)
    n, (w, h) = render(a.run, a.out, a.field, a.chains, a.every, a.start, a.end, a.fps, a.size, a.crf,
                       a.max_frames, a.vmin, a.vmax, a.title, a.frame_png, a.rss_log)
    print(f"movie: wrote {a.out}: {n} frames, {w}x{h}, {a.fps} fps", file=sys.stderr)


if __name__ == "__main__":
    main()
