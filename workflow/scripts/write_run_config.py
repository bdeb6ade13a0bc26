"""Snakemake script: write a run's kernel config; its id is the hash of this content."""
import os
from pathlib import Path

sm = snakemake  # noqa: F821 (the snakemake global)
out = Path(sm.output[0])
tmp = out.with_name(out.name + ".partial")
tmp.write_text(sm.params.text + "\n")
os.replace(tmp, out)
Path(sm.log[0]).write_text(f"wrote {out}\n")
