# The runs of workflow/rules/scenes.smk: the cooling scene's seeds and each seed's kernel config
# (the gas of `scenes.cooling.config` with its seed).
COOLING = config["scenes"]["cooling"]
COOLING_SEEDS = [1 + config["seed_offset"] + k for k in range(COOLING["seeds"])]
COOLING_RUNS = [f"results/scenes/cooling/s{seed}/run.h5" for seed in COOLING_SEEDS]


def cooling_config_text(wildcards):
    cfg = json.loads(Path(COOLING["config"]).read_text())
    cfg["seed"] = int(wildcards.seed)
    return json.dumps(cfg, indent=2, sort_keys=True)
