"""Snakemake script: write results/index.md."""
import json
import os
from pathlib import Path

import _repo  # noqa: F401 (puts the repository root on sys.path)
from shearcell_analysis.provenance import git_revision
from workflow.lib.page import render

sm = snakemake  # noqa: F821
benchmarks = {Path(p).stem: p for p in sm.input.benchmarks}
text = render(json.loads(sm.params.figures), dict(sm.params.studies), Path(sm.input.checks).read_text(),
              benchmarks, sm.params.profile, git_revision())
out = Path(sm.output[0])
tmp = out.with_name(out.name + ".partial")
tmp.write_text(text)
os.replace(tmp, out)
Path(sm.log[0]).write_text(f"wrote {sm.output[0]} ({len(text)} characters)\n")
