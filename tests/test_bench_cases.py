"""`shearcell bench`: the named cases run, each on the state it says it runs on (docs/speed.md)."""
import json
import re
import subprocess

import pytest
from conftest import ROOT

KERNEL = ROOT / "build" / "bin" / "shearcell"
pytestmark = pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built (./install.sh)")

# A small cell (~410 disks at the paper's phi), quick to prepare.
SMALL = {"fill": {"phi": 0.811},
         "walls": {"inner": {"radius": 0.05, "omega": 1.0}, "outer": {"radius": 0.10}},
         "bottom_friction": {"mu": 2e-5},
         "protocol": {"compression_rate": 0.05, "relax_time": 0.2, "shear_time": 600.0},
         "output": {"snapshots": {"count": 0}}}


def bench(tmp_path, *args):
    cfg = tmp_path / "small.json"
    cfg.write_text(json.dumps(SMALL))
    r = subprocess.run([str(KERNEL), "bench", "--config", str(cfg), "--warm", "0.1", *args], capture_output=True,
                       text=True, timeout=600)
    assert r.returncode == 0, r.stderr[-2000:]
    return r


def table(stdout):
    rows = {}
    for line in stdout.splitlines()[1:]:
        f = line.split()
        if not f:  # the table ends at a blank line; the floor's overheads follow
            break
        rows[f[0]] = {"ns_min": float(f[1]), "ns_max": float(f[2]), "ratio": float(f[3]), "contacts": float(f[4])}
    return rows


def test_list_names_every_case():
    r = subprocess.run([str(KERNEL), "bench", "--list"], capture_output=True, text=True, check=True)
    names = [l.split()[0] for l in r.stdout.splitlines()]
    for n in ("sheared", "rest", "no-bottom-friction", "smooth-walls", "snapshots", "contacts",
              "particles", "lammps-model", "two-threads"):
        assert n in names
    # a case per tangential and damping law but the reference's, named from the kernel's lists
    schema = json.loads(subprocess.run([str(KERNEL), "schema", "--json"], capture_output=True, text=True,
                                       check=True).stdout)
    contact = schema["properties"]["contact"]["properties"]
    for key, prefix in (("tangential_law", "tangential"), ("normal_law", "normal")):
        laws = set(contact[key]["enum"]) - {contact[key]["default"]}
        assert laws and {n[len(prefix) + 1:] for n in names if n.startswith(prefix + "-")} == laws, key


def test_cases_on_one_state(tmp_path):
    cases = [n.split()[0] for n in subprocess.run([str(KERNEL), "bench", "--list"], capture_output=True, text=True,
                                                  check=True).stdout.splitlines()]
    cases = [c for c in cases if c != "rest"]  # rest prepares 50 s of its own
    r = bench(tmp_path, "--case", ",".join(cases), "--steps", "300", "--repeat", "2")
    rows = table(r.stdout)
    assert list(rows) == cases
    # The floor's overheads: one line per other case, its minimum over the floor's.
    over = {l.split()[1]: float(l.split()[2]) for l in r.stdout.splitlines() if l.startswith("overhead_over_floor ")}
    assert set(over) == set(cases) - {"floor"}
    for name, x in over.items():
        assert x == pytest.approx(rows[name]["ns_min"] / rows["floor"]["ns_min"], rel=2e-2), name
    assert re.search(r"^floor: neighbour search \d+\.\d+ ns per particle-step", r.stdout, re.M)
    for name, row in rows.items():
        assert 0 < row["ns_min"] <= row["ns_max"], name
    ref = rows["sheared"]["contacts"]
    assert ref > 2.0  # a sheared packing, not a gas
    # The same state: the cases that keep the disks where they are keep their contacts (the
    # smooth rings stand where the bumps stood; the particles scene keeps the rings).
    for name in ("floor", "tangential-spring", "no-bottom-friction", "smooth-walls", "snapshots", "contacts", "particles", "lammps-model",
                 "two-threads"):
        assert abs(rows[name]["contacts"] - ref) < 0.25 * ref, name
    # Without rings nothing holds the packing: it comes apart.
    assert rows["particles-free"]["contacts"] < 0.5 * ref
    # Two repeats per case were timed, alternating.
    assert len(re.findall(r"bench: sheared +round", r.stderr)) == 2


def test_one_case_keeps_the_old_output(tmp_path):
    r = bench(tmp_path, "--steps", "200")
    keys = [l.split()[0] for l in r.stdout.splitlines()]
    assert keys == ["case", "disks", "steps", "contacts_per_disk", "table_rebuilds", "ns_per_particle_step"]
    assert r.stdout.splitlines()[0] == "case sheared"


def test_unknown_case_is_an_input_error(tmp_path):
    r = subprocess.run([str(KERNEL), "bench", "--case", "nonesuch"], capture_output=True, text=True)
    assert r.returncode == 2 and "no case 'nonesuch'" in r.stderr


def test_state_from_a_run(tmp_path):
    """--state: the cases start from a snapshot of a run.h5 instead of a prepared state."""
    cfg = dict(SMALL, protocol={"compression_rate": 0.05, "relax_time": 0.2, "shear_time": 0.3},
               output={"snapshots": {"start": 0.2, "interval": 0.1, "count": 1}, "progress_interval": 1e6})
    (tmp_path / "run.json").write_text(json.dumps(cfg))
    subprocess.run([str(KERNEL), "run", "run.json", "-o", "run.h5", "--quiet"], cwd=tmp_path, check=True)
    r = subprocess.run([str(KERNEL), "bench", "--state", "run.h5", "--case", "sheared,lammps-model", "--steps", "200"],
                       cwd=tmp_path, capture_output=True, text=True, timeout=300)
    assert r.returncode == 0, r.stderr[-2000:]
    assert "reference state: run.h5 frame 0 of 1" in r.stderr
    rows = table(r.stdout)
    assert set(rows) == {"sheared", "lammps-model"}
    assert rows["sheared"]["contacts"] > 2.0


def test_versus_reads_the_bench_table_and_takes_each_binarys_minimum():
    import importlib.util
    spec = importlib.util.spec_from_file_location("versus", ROOT / "bench" / "versus.py")
    versus = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(versus)
    out = ("bench: disks 2911\ncase                   ns_min   ns_max    ratio  contacts  what\n"
           "sheared                 44.58    45.96    1.000      2.71  the reference\n"
           "springs                 36.97    42.71    0.829      2.03  tangential springs\n"
           "\nfloor: neighbour search 0.31 ns per particle-step besides (left out of the floor)\n"
           "overhead_over_floor sheared 1.046\n")
    assert versus.table(out) == {"sheared": 44.58, "springs": 36.97}
    one = "case sheared\ndisks 2911\nsteps 200\ncontacts_per_disk 2.78\ntable_rebuilds 1\nns_per_particle_step 41.01\n"
    assert versus.table(one) == {"sheared": 41.01}
    with pytest.raises(ValueError):
        versus.table("no table here\n")
    r = versus.compare([{"sheared": 10.0}, {"sheared": 9.0}], [{"sheared": 9.9}, {"sheared": 12.0}])
    assert r["sheared"]["a_ns"] == 9.0 and r["sheared"]["b_ns"] == 9.9
    assert abs(r["sheared"]["ratio"] - 1.1) < 1e-12
    # a case the two kernels name differently, reported under B's name
    assert versus.case_names("sheared,springs=tangential-spring") == (["sheared", "springs"], ["sheared", "tangential-spring"])
    r = versus.compare([{"springs": 12.0}], [{"tangential-spring": 11.0}], ["springs"], ["tangential-spring"])
    assert list(r) == ["tangential-spring"] and abs(r["tangential-spring"]["ratio"] - 11 / 12) < 1e-12
