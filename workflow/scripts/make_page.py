"""Snakemake script: write results/index.md."""
import json
import sys
from pathlib import Path

import _repo  # noqa: F401,E402 (puts the repository root on sys.path)
from shearcell_analysis.page import render  # noqa: E402
from shearcell_analysis.provenance import git_revision  # noqa: E402

sm = snakemake  # noqa: F821
benchmarks = {Path(p).stem: p for p in sm.input.benchmarks}
text = render(json.loads(sm.params.figures), dict(sm.params.studies), Path(sm.input.checks).read_text(),
              benchmarks, sm.params.profile, git_revision())
Path(sm.output[0]).write_text(text)
Path(sm.log[0]).write_text(f"wrote {sm.output[0]} ({len(text)} characters)\n")
