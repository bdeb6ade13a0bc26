"""Snakemake script: write a run's kernel config; its id is the hash of this content."""
from pathlib import Path

sm = snakemake  # noqa: F821 (the snakemake global)
Path(sm.output[0]).write_text(sm.params.text + "\n")
Path(sm.log[0]).write_text(f"wrote {sm.output[0]}\n")
