"""Snakemake script: reduce one run file to results/reduced/<id>.nc."""
import logging
from pathlib import Path

import _repo  # noqa: F401 (puts the repository root on sys.path)
from shearcell_analysis.reduce import reduce_run, write_netcdf

sm = snakemake  # noqa: F821 (the snakemake global)
logging.basicConfig(filename=sm.log[0], level=logging.INFO)
run_id = Path(sm.output[0]).stem
logging.info("reducing %s", sm.input.run)
ds = reduce_run(sm.input.run, dict(sm.params.reduce), run_id=run_id, profile=sm.params.profile)
write_netcdf(ds, sm.output[0], f"snakemake rule reduce_run: workflow/scripts/reduce_run.py {sm.input.run} -> {sm.output[0]}")
logging.info("wrote %s: %s", sm.output[0], ", ".join(sorted(ds.data_vars)))
