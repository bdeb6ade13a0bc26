"""The errors of the data contract: a file that breaks docs/data-format.md."""


class ContractError(ValueError):
    """A file that does not follow docs/data-format.md; the message names the file and why."""


class ChecksumError(ContractError):
    """A result file whose bytes do not match the checksum in its userblock (or that has none)."""
