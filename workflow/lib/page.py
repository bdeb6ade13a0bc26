"""The results page: every figure with its caption, its studies and runs, their wall times,
and the paper-checks table. Markdown, so it reads offline in any viewer or on a forge."""
import ast
import csv
import json
from pathlib import Path


def caption(script):
    """The figure script's docstring: the caption lives beside the code that draws it."""
    doc = ast.get_docstring(ast.parse(Path(script).read_text())) or ""
    return " ".join(doc.split())


def wall_time(benchmark):
    """Seconds from a Snakemake benchmark file (column s), or None if absent."""
    try:
        with open(benchmark) as fh:
            row = next(csv.DictReader(fh, delimiter="\t"))
        return float(row["s"])
    except (OSError, StopIteration, KeyError, ValueError):
        return None


def _demote(md):
    """Nest the checks report's headings under this page's "Paper checks" section."""
    return "\n".join("##" + line if line.startswith("#") else line for line in md.splitlines())


def _fmt_time(s):
    if s is None:
        return "-"
    return f"{s:.0f} s" if s < 600 else f"{s / 3600:.2f} h"


def render(figures, studies, checks_md, benchmarks, profile, source):
    """figures: {"NN": {script, studies, runs}}; studies: {name: JSON text of make_study's
    description}; benchmarks: {run_id: path}."""
    studies = {k: json.loads(v) if isinstance(v, str) else v for k, v in studies.items()}
    times = {rid: wall_time(path) for rid, path in benchmarks.items()}
    where = {}
    for name, s in studies.items():
        for v, rids, seeds in zip(s["values"], s["run_ids"], s.get("seeds") or [None] * len(s["values"])):
            pname = (s.get("parameter") or {}).get("name")
            rids = rids if isinstance(rids, list) else [rids]
            for k, rid in enumerate(rids):
                parts = [] if v is None else [f"{pname} = {v:g}"]
                if seeds and len(rids) > 1:
                    parts.append(f"seed {seeds[k]}")
                where.setdefault(rid, []).append(name + (f" ({', '.join(parts)})" if parts else ""))
    lines = [f"# shearcell results — profile `{profile}`", "",
             f"Source revision `{source}`. Every figure of Schöllmann, PRE 59, 889 (1999), rebuilt by "
             "`snakemake --cores all all`; run ids are hashes of the kernel configs "
             "(`runs/<id>/config.json`).", "", "## Paper checks", "", _demote(checks_md).strip(), "", "## Figures", ""]
    for n in sorted(figures):
        f = figures[n]
        lines += [f"### Fig. {int(n)}", "", caption(f["script"]), "",
                  f"![Fig. {int(n)}](figures/fig{n}.png)", "",
                  f"[PDF](figures/fig{n}.pdf) · script `{f['script']}` · studies: "
                  + ", ".join(f"`{s}`" for s in f["studies"]), ""]
        if f["runs"]:
            lines += ["| run | used as | wall time |", "|---|---|---|"]
            lines += [f"| [`{rid}`](runs/{rid}/config.json) | {'; '.join(where.get(rid, []))} | {_fmt_time(times.get(rid))} |"
                      for rid in f["runs"]]
            lines.append("")
    total = sum(t for t in times.values() if t)
    lines += ["## Runs", "", f"{len(times)} simulations, {_fmt_time(total)} of kernel wall time in all.", "",
              "| run | used as | wall time |", "|---|---|---|"]
    lines += [f"| [`{rid}`](runs/{rid}/config.json) | {'; '.join(where.get(rid, []))} | {_fmt_time(times[rid])} |"
              for rid in sorted(times)]
    return "\n".join(lines) + "\n"
