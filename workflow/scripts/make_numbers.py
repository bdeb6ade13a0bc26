"""Snakemake script: write results/numbers.json (workflow/lib/numbers.py)."""
import json
import os
from pathlib import Path

import _repo  # noqa: F401 (puts the repository root on sys.path)
from shearcell_analysis.provenance import git_revision
from workflow.lib.numbers import collect
from workflow.lib.page import caption

sm = snakemake  # noqa: F821
figures = {n: {"caption": caption(f["script"]), **f} for n, f in sm.params.figures.items()}
# the config files as the command line named them, relative to the checkout when inside it
configs = [os.path.relpath(c) if os.path.abspath(c).startswith(os.getcwd() + os.sep) else c
           for c in sm.params.config_files]
doc = collect(".", config_files=configs, profile=sm.params.profile, cores=sm.params.cores,
              revision=git_revision(), figures=figures)
out = Path(sm.output[0])
tmp = out.with_name(out.name + ".partial")
tmp.write_text(json.dumps(doc, indent=1, ensure_ascii=False, sort_keys=True) + "\n")
os.replace(tmp, out)
Path(sm.log[0]).write_text(f"wrote {out}: {doc['checks']['total']} checks, {doc['main_job']['simulations']} simulations, "
                           f"sections {sorted(doc)}\n")
