# The tradeoff sweep's points and their arguments (functions only: the rules are in tradeoff.smk).
sys.path.insert(0, str(Path(workflow.basedir) / "scripts"))
import tradeoff_plan  # noqa: E402

try:
    TRADEOFF = tradeoff_plan.load(config["tradeoff_config"])
    TRADEOFF_CELL = tradeoff_plan.cell_points(TRADEOFF, config, KERNEL_SCHEMA)
except (tradeoff_plan.TradeoffError, OSError) as err:
    raise WorkflowError(f"tradeoff_config: {err}") from None
TRADEOFF_GAS = tradeoff_plan.gas_points(TRADEOFF)
TRADEOFF_COLLISIONS = tradeoff_plan.collision_ids(TRADEOFF)
# Each rule's code: editing the figure script redraws, never reruns a simulation.
TRADEOFF_CODE = {
    name: [f"workflow/scripts/tradeoff_{m}.py" for m in mods]
    for name, mods in {"twobody": ["kernel", "twobody"], "cell": ["kernel", "plan", "cell"],
                       "collect": ["plan", "collect"], "figure": ["figure"]}.items()
}
TRADEOFF_OUT = "results/tradeoff"


def tradeoff_point(kind, wildcards):
    table = {"gas": TRADEOFF_GAS, "cell": TRADEOFF_CELL}[kind]
    if wildcards.point not in table:
        raise WorkflowError(f"tradeoff: no {kind} point {wildcards.point}")
    return table[wildcards.point]


def tradeoff_gas_args(p):
    g = TRADEOFF["gas"]
    d_small = config["kernel"].get("species", [{}])[0].get("diameter", 7.42e-3)
    skin = (p.skin if p.skin is not None else 0.1) * d_small
    args = [f"--integrator {p.integrator}", f"--tc-over-dt {p.tc_over_dt:g}",
            f"--n {g['n']}", f"--speed {g['speed']:g}", f"--radius {g['R']:g}", f"--duration {g['duration']:g}",
            "--seeds " + ",".join(str(s) for s in g["seeds"])]
    if p.skin is not None or p.near_skin is not None:
        args.append(f"--skin {skin:.12g}")
    if p.near_skin is not None:
        args.append(f"--near-skin {p.near_skin * skin:.12g}")
    return " ".join(args)
