"""The one-disk scene of claim 2: a small disk sliding at 0.01 m/s on the bottom plate with
mu_bottom = 2e-5 (Table II), no rings, long enough to stop (v0 / (mu g) = 51 s).

python3 -m paper_checks.stop_scene OUT.json
"""
from __future__ import annotations

import json
import sys

V0 = 0.01           # m/s, "approximately the velocity of the inner ring" (Sec. IV C)
MU_BOTTOM = 2e-5    # Table II
DURATION = 60.0     # s, past the expected stop
INTERVAL = 0.5      # s between snapshots: 1% of the stopping time


def stop_scene_config() -> dict:
    return {
        "scene": "particles",
        "particles": [{"position": [0.0, 0.0], "velocity": [V0, 0.0], "radius": 7.42e-3 / 2}],
        "bottom_friction": {"mu": MU_BOTTOM},
        "protocol": {"shear_time": DURATION},
        "output": {"snapshots": {"start": 0.0, "interval": INTERVAL,
                                 "count": int(round(DURATION / INTERVAL)) + 1}},
    }


def main(argv=None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 1:
        print(__doc__, file=sys.stderr)
        return 2
    with open(argv[0], "w", encoding="utf-8") as f:
        json.dump(stop_scene_config(), f, indent=2)
        f.write("\n")
    return 0


if __name__ == "__main__":
    sys.exit(main())
