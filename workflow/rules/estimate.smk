# Before the first simulation the workflow says how many it will make and about how long they
# take on the cores given, and while they run how many are done (workflow/lib/estimate.py).
# A log handler rather than `onstart:`, which Snakemake skips in a dry run, where a newcomer
# asks "how long?". Only in the process that schedules the jobs, not in a cluster job's.
from snakemake.common import Mode
from snakemake.logging import logger
from workflow.lib.estimate import Progress, pending_simulations

if workflow.mode == Mode.default:
    logger.log_handler.append(Progress(
        say=logger.info,
        planned=len(RUN_IDS),
        configs=PLAN.runs,
        kernel=KERNEL_BIN,
        # --cores, or the jobs a cluster runs at once
        cores=lambda: getattr(workflow, "_cores", None) or getattr(workflow, "nodes", None) or 1,
        pending=lambda: pending_simulations(workflow, RUN_IDS),
        dryrun=bool(getattr(logger, "dryrun", False)),
    ))
