"""tools/same_run.py: two run files are the same simulation only when every dataset is
identical bit for bit (NaN equal to NaN); attributes are not compared."""
import sys
from pathlib import Path

import h5py
import numpy as np
sys.path.insert(0, str(Path(__file__).resolve().parent.parent / "tools"))
import same_run  # noqa: E402


def _file(path, x, revision="a"):
    with h5py.File(path, "w") as f:
        f.attrs["revision"] = revision
        f["particles/all/position/value"] = x
        f["observables/n_contacts/value"] = np.array([1, 2, 3])
    return path


def test_identical_datasets_with_other_attributes_are_the_same_run(tmp_path):
    x = np.array([[0.1, np.nan], [0.3, 0.4]])
    a, b = _file(tmp_path / "a.h5", x), _file(tmp_path / "b.h5", x.copy(), revision="b")
    assert same_run.main([str(a), str(b)]) == 0


def test_one_bit_or_a_missing_dataset_is_another_run(tmp_path, capsys):
    x = np.array([[0.1, 0.2], [0.3, 0.4]])
    y = x.copy()
    y[1, 1] = np.nextafter(y[1, 1], 1.0)
    a, b = _file(tmp_path / "a.h5", x), _file(tmp_path / "b.h5", y)
    assert same_run.main([str(a), str(b)]) == 1
    assert "differs: particles/all/position/value" in capsys.readouterr().out
    with h5py.File(b, "a") as f:
        del f["observables/n_contacts/value"]
    ok, differ, only = same_run.compare(a, b)
    assert only == ["observables/n_contacts/value"] and differ == ["particles/all/position/value"]
