"""Snakemake script: concatenate a study's reduced runs along its parameter."""
import json
import logging

import _repo  # noqa: F401 (puts the repository root on sys.path)
from shearcell_analysis.reduce import write_netcdf
from shearcell_analysis.studies import make_study

sm = snakemake  # noqa: F821 (the snakemake global)
logging.basicConfig(filename=sm.log[0], level=logging.INFO)
description = json.loads(sm.params.study)
ds = make_study(list(sm.input.runs), description)
write_netcdf(ds, sm.output[0], f"snakemake rule make_study: workflow/scripts/make_study.py "
             f"study {description['name']} from {' '.join(sm.input.runs)} -> {sm.output[0]}")
logging.info("wrote %s from %d runs", sm.output[0], len(sm.input.runs))
