"""Snakemake script: concatenate a study's reduced runs along its parameter."""
import json
import logging
import sys
from pathlib import Path

import _repo  # noqa: F401,E402 (puts the repository root on sys.path)
from shearcell_analysis.reduce import write_netcdf  # noqa: E402
from shearcell_analysis.studies import make_study  # noqa: E402

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
description = json.loads(snakemake.params.study)  # noqa: F821
ds = make_study(list(snakemake.input.runs), description)  # noqa: F821
write_netcdf(ds, snakemake.output[0])  # noqa: F821
logging.info("wrote %s from %d runs", snakemake.output[0], len(snakemake.input.runs))  # noqa: F821
