"""Every key of the workflow's config schemas has a description and a default."""
from conftest import ROOT

from workflow.lib.plan import load_yaml



def walk(schema, where, found):
    if isinstance(schema, dict):
        for name, sub in schema.get("properties", {}).items():
            found.append((where, name, sub))
        for key, sub in schema.items():
            if key == "properties":
                for name, s in sub.items():
                    walk(s, f"{where}/{name}", found)
            elif isinstance(sub, (dict, list)):
                walk(sub, f"{where}/{key}" if key == "definitions" or where.endswith("definitions") else where, found)
    elif isinstance(schema, list):
        for s in schema:
            walk(s, where, found)
    return found


def test_every_key_has_description_and_default():
    for tag, name in (("config", "config.schema.yaml"), ("kernel", "kernel.schema.yaml")):
        schema = load_yaml(str(ROOT / "workflow" / "schemas" / name))
        keys = walk(schema, "", [])
        assert len(keys) > 30
        for where, key, sub in keys:
            assert "description" in sub, (tag, where, key)
            if not sub.get("x-required"):  # the kernel schema marks its required keys
                assert "default" in sub, (tag, where, key)
    # and the schemas refuse unknown keys in every object they define
    text = (ROOT / "workflow" / "schemas" / "config.schema.yaml").read_text()
    assert text.count("additionalProperties: false") >= 6


def test_reduction_defaults_are_the_schemas():
    """A reduction called without settings averages as the workflow's defaults do: the
    analysis keeps its own copy for callers outside the workflow, and the two must not drift
    (a reduction by hand and one by the workflow would then differ)."""
    from plan_helpers import SCHEMA
    from workflow.lib.plan import validated

    from shearcell_analysis.reduce import PAPER_SETTINGS

    cfg, _ = validated({}, SCHEMA)
    assert PAPER_SETTINGS == cfg["reduce"]
