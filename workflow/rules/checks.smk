# PLACEHOLDER: the paper-checks engineer replaces this file (rule `checks`, paper_checks/).
# It exists so that the workflow parses and the page rule has its input before they land.


rule checks:
    input:
        expand("results/studies/{study}.nc", study=STUDY_NAMES),
    output:
        json="results/checks.json",
        md="results/checks.md",
    log:
        "logs/checks.log",
    resources:
        mem_mb=500,
        runtime=5,
    run:
        Path(output.json).write_text('{"claims": [], "note": "paper_checks not implemented yet"}\n')
        Path(output.md).write_text("| claim | verdict |\n|---|---|\n| (paper_checks not implemented yet) | - |\n")
        Path(log[0]).write_text("placeholder checks rule\n")
