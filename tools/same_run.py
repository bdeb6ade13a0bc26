"""Are two run files the same simulation, bit for bit? Compares every dataset of two H5MD run
files (positions, velocities, forces, contacts, observables) exactly, NaN equal to NaN; the
attributes (the kernel's revision, the run's wall time) are not compared. Exit 0 when every
dataset is identical, 1 when one differs or is in one file only.

    /usr/bin/python3 tools/same_run.py A.h5 B.h5

What it is for: a change that should not move a result (a refactor of the kernel) run on the
same config by the binaries of both revisions (docs/jammed.md, "Side by side").
"""
import sys

import h5py
import numpy as np


def datasets(f):
    out = {}
    f.visititems(lambda name, obj: out.__setitem__(name, obj[()]) if isinstance(obj, h5py.Dataset) else None)
    return out


def same(x, y):
    x, y = np.asarray(x), np.asarray(y)
    if x.shape != y.shape or x.dtype != y.dtype:
        return False
    return bool(np.array_equal(x, y, equal_nan=x.dtype.kind in "fc"))


def compare(a_path, b_path):
    """(names identical, names that differ, names in one file only)"""
    with h5py.File(a_path, "r") as a, h5py.File(b_path, "r") as b:
        da, db = datasets(a), datasets(b)
    both = sorted(set(da) & set(db))
    differ = [n for n in both if not same(da[n], db[n])]
    return [n for n in both if n not in differ], differ, sorted(set(da) ^ set(db))


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    if len(argv) != 2:
        print(__doc__, file=sys.stderr)
        return 2
    ok, differ, only = compare(*argv)
    for n in differ:
        print(f"differs: {n}")
    for n in only:
        print(f"in one file only: {n}")
    print(f"{len(ok)} datasets bit-identical, {len(differ)} differ, {len(only)} in one file only")
    return 0 if not differ and not only else 1


if __name__ == "__main__":
    sys.exit(main())
