"""The workflow's kernel schema is the kernel's key table (kernel/src/io/keys.cpp), and every
kernel config the repository holds or plans is one the kernel accepts.

The kernel test Keys.GeneratedFilesAreUpToDate compares the files' text with the table; this
checks what a YAML reader makes of that text (the same data as `shearcell schema --json`),
and runs `shearcell validate` on the examples and on every run the plans of config/paper.yaml
and config/smoke.yaml make."""
import json
import subprocess

import jsonschema
import pytest
from conftest import ROOT
from plan_helpers import merged, plan_of

from workflow.lib.plan import load_yaml

KERNEL = ROOT / "build" / "bin" / "shearcell"
needs_kernel = pytest.mark.skipif(not KERNEL.exists(), reason="build/bin/shearcell not built (./install.sh)")


def kernel_schema_from_kernel():
    out = subprocess.run([str(KERNEL), "schema", "--json"], capture_output=True, text=True, check=True).stdout
    return json.loads(out)


@needs_kernel
def test_yaml_schema_reads_as_the_kernel_table():
    from_file = load_yaml(str(ROOT / "workflow" / "schemas" / "kernel.schema.yaml"))
    assert from_file == kernel_schema_from_kernel()
    jsonschema.Draft7Validator.check_schema(from_file)


def repo_configs():
    configs = {p.name: json.loads(p.read_text()) for p in sorted((ROOT / "examples").glob("*.json"))}
    smoke = load_yaml(str(ROOT / "config" / "smoke.yaml"))
    for name, cfg in (("paper", merged()), ("smoke", merged(smoke))):
        for rid, run in plan_of(cfg).runs.items():
            configs[f"{name}:{rid}"] = run
    return configs


@needs_kernel
def test_every_repo_config_is_valid_for_schema_and_kernel(tmp_path):
    schema = load_yaml(str(ROOT / "workflow" / "schemas" / "kernel.schema.yaml"))
    validator = jsonschema.Draft7Validator(schema)
    configs = repo_configs()
    assert len(configs) > 20
    for name, cfg in configs.items():
        errors = list(validator.iter_errors(cfg))
        assert not errors, f"{name}: {errors[0].message}"
        path = tmp_path / "config.json"
        path.write_text(json.dumps(cfg))
        res = subprocess.run([str(KERNEL), "validate", str(path)], capture_output=True, text=True)
        assert res.returncode == 0, f"{name}: {res.stderr}"
