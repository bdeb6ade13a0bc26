"""The data contract of docs/data-format.md, in one place: the one reader (and writer) of its files.

Everything that opens a kernel result (`run.h5`, section 1) or a reduced/study NetCDF file
(sections 2 and 3) goes through this package: the reductions, the figures (figures/_common.py),
the paper checks (paper_checks/results.py) and the test writers (tests/synthetic*.py). A file
that breaks the contract raises ContractError, whose message names the file and the element.
Every file it reads is sealed (checksum.py) and refused when the seal is missing or broken.

One module per job, one import (`from shearcell_analysis import contract`):
- names: the H5MD element names and the contact partner kinds;
- checksum: the 512-byte userblock seal (`verify_result`, `seal_result`);
- runfile: `read_run` (a run file into numpy arrays, times relative to the start of shear),
  `read_parameters`, `read_velocities`;
- frames: `RunFrames`, a run file one snapshot at a time;
- geometry: `Geometry`, the lengths and speeds the normalisation uses;
- netcdf: `open_dataset`, `write_dataset` (atomic, compressed, CF `history`, byte-reproducible,
  sealed), the study parameter dim, the run configs of a study file, the force tail's sign.
"""
from .checksum import CHECKSUM_HEADER, HDF5_SIGNATURE, USERBLOCK, checksum_problem, seal_result, verify_result
from .errors import ChecksumError, ContractError
from .frames import RunFrames, Snapshot
from .geometry import Geometry
from .names import (ANGULAR_VELOCITY, CONTACT_FIELDS, CONTACTS, DISKS, MASS, OBSERVABLES, PARAMETERS, PARTNER_KINDS,
                    PARTNER_KINDS_ATTR, PHASE_END, PHASE_MEASURED, PHASE_NAMES, PHASE_START, PHASES, POSITION, RADIUS,
                    SCENE_POSITIONS, SHEAR, SPECIES, TIME_SERIES, VELOCITY, WALLS, partner_kinds)
from .netcdf import (COMPRESS_FROM, COMPRESSION, ENGINE, PARAMETER_DIM_ATTR, config_of, geometry_of, history_line,
                     open_dataset, parameter_dim, run_configs, tail_decay_rate, walls_of, write_dataset)
from .runfile import Contacts, Phase, Run, read_parameters, read_run, read_velocities

__all__ = [
    "CHECKSUM_HEADER", "HDF5_SIGNATURE", "USERBLOCK", "checksum_problem", "seal_result", "verify_result",
    "ChecksumError", "ContractError", "RunFrames", "Snapshot", "Geometry",
    "ANGULAR_VELOCITY", "CONTACT_FIELDS", "CONTACTS", "DISKS", "MASS", "OBSERVABLES", "PARAMETERS", "PARTNER_KINDS",
    "PARTNER_KINDS_ATTR", "PHASE_END", "PHASE_MEASURED", "PHASE_NAMES", "PHASE_START", "PHASES", "POSITION", "RADIUS",
    "SCENE_POSITIONS", "SHEAR", "SPECIES", "TIME_SERIES", "VELOCITY", "WALLS", "partner_kinds",
    "COMPRESS_FROM", "COMPRESSION", "ENGINE", "PARAMETER_DIM_ATTR", "config_of", "geometry_of", "history_line",
    "open_dataset", "parameter_dim", "run_configs", "tail_decay_rate", "walls_of", "write_dataset",
    "Contacts", "Phase", "Run", "read_parameters", "read_run", "read_velocities",
]
