"""Snakemake script: reduce one run file to results/reduced/<id>.nc."""
import logging
import sys
from pathlib import Path

import _repo  # noqa: F401,E402 (puts the repository root on sys.path)
from shearcell_analysis.reduce import reduce_run, write_netcdf  # noqa: E402

logging.basicConfig(filename=snakemake.log[0], level=logging.INFO)  # noqa: F821
run_id = Path(snakemake.output[0]).stem  # noqa: F821
logging.info("reducing %s", snakemake.input.run)  # noqa: F821
ds = reduce_run(snakemake.input.run, dict(snakemake.params.reduce), run_id=run_id,  # noqa: F821
                profile=snakemake.params.profile)  # noqa: F821
write_netcdf(ds, snakemake.output[0])  # noqa: F821
logging.info("wrote %s: %s", snakemake.output[0], ", ".join(sorted(ds.data_vars)))  # noqa: F821
