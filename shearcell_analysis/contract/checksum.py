"""The seal of every file the pipeline makes and reads (docs/data-format.md, "Checksum"): the
file's first 512 bytes are an HDF5 userblock holding a header with the SHA-256 of every byte
after it. The kernel seals its run files (`shearcell verify FILE` checks them); the reductions
seal their NetCDF files the same way (netcdf.write_dataset). A file without the seal, or whose
bytes do not match it, is refused: there is no unsealed fallback.
"""
import hashlib
from pathlib import Path

from .errors import ChecksumError, ContractError

USERBLOCK = 512
CHECKSUM_HEADER = "shearcell-result 1\n"
HDF5_SIGNATURE = b"\x89HDF\r\n\x1a\n"


def _header(digest_hex, nbytes):
    text = f"{CHECKSUM_HEADER}sha256 {digest_hex}\nbytes {nbytes}\n".encode("ascii")
    return text + b"\0" * (USERBLOCK - len(text))


def _digest_after_userblock(path):
    h = hashlib.sha256()
    n = 0
    with open(path, "rb") as fh:
        fh.seek(USERBLOCK)
        while True:
            chunk = fh.read(1 << 22)
            if not chunk:
                break
            h.update(chunk)
            n += len(chunk)
    return h.hexdigest(), n


def checksum_problem(path):
    """None when path is a complete, undamaged sealed file; else the reason, in words."""
    path = Path(path)
    try:
        if not path.is_file():
            return "missing" if not path.exists() else "not a regular file"
        size = path.stat().st_size
        with open(path, "rb") as fh:
            head = fh.read(USERBLOCK + len(HDF5_SIGNATURE))
    except OSError as e:
        return f"cannot read it: {e.strerror or e}"
    if size < USERBLOCK:
        return f"truncated: {size} bytes, shorter than the {USERBLOCK}-byte checksum header"
    if head.startswith(HDF5_SIGNATURE):
        return "no checksum: an HDF5 file without the shearcell userblock (not sealed, or its seal stripped)"
    text = head[:USERBLOCK]
    try:
        lines = text.rstrip(b"\0").decode("ascii").split("\n")
        assert lines[0] + "\n" == CHECKSUM_HEADER and lines[1].startswith("sha256 ") and lines[2].startswith("bytes ")
        stated, nbytes = lines[1][7:], int(lines[2][6:])
        assert len(stated) == 64 and all(c in "0123456789abcdef" for c in stated)
        assert text == _header(stated, nbytes)
    except (UnicodeDecodeError, AssertionError, IndexError, ValueError):
        return f"no valid shearcell checksum header in its first {USERBLOCK} bytes (damaged, or not a shearcell result)"
    if size - USERBLOCK != nbytes:
        return f"{size - USERBLOCK} bytes after the header, the checksum covers {nbytes} (truncated or extended)"
    actual, _ = _digest_after_userblock(path)
    if actual != stated:
        return f"SHA-256 mismatch: the header says {stated[:16]}..., the bytes give {actual[:16]}... (damaged)"
    return None


def verify_result(path):
    """Raise ChecksumError (naming the file) unless path is an undamaged sealed file."""
    problem = checksum_problem(path)
    if problem:
        raise ChecksumError(f"{path}: {problem}")


def seal_result(path):
    """Write the checksum header into the userblock of an HDF5 file created with
    userblock_size=USERBLOCK (h5py: File(path, "w", userblock_size=contract.USERBLOCK))."""
    with open(path, "rb") as fh:
        fh.seek(USERBLOCK)
        if fh.read(len(HDF5_SIGNATURE)) != HDF5_SIGNATURE:
            raise ContractError(f"{path}: not an HDF5 file with a {USERBLOCK}-byte userblock")
    digest, n = _digest_after_userblock(path)
    with open(path, "r+b") as fh:
        fh.write(_header(digest, n))
