"""Loading and validating claims.yaml."""
from __future__ import annotations

import json
from pathlib import Path

import jsonschema
import yaml

HERE = Path(__file__).parent
DEFAULT_CLAIMS = HERE / "claims.yaml"
SCHEMA = HERE / "claims.schema.json"


def load(path=DEFAULT_CLAIMS) -> dict:
    with open(path, encoding="utf-8") as f:
        doc = yaml.safe_load(f)
    try:
        jsonschema.validate(doc, json.loads(SCHEMA.read_text()))
    except jsonschema.ValidationError as e:
        where = "/".join(str(p) for p in e.absolute_path) or "(top level)"
        cid = ""
        if len(e.absolute_path) >= 2 and e.absolute_path[0] == "claims":
            claim = doc["claims"][e.absolute_path[1]]
            cid = f" (claim {claim.get('id', '?')})" if isinstance(claim, dict) else ""
        raise ValueError(f"{path}: {where}{cid}: {e.message}") from None
    ids = [c["id"] for c in doc["claims"]]
    dup = {i for i in ids if ids.count(i) > 1}
    if dup:
        raise ValueError(f"{path}: duplicate claim ids {sorted(dup)}")
    from .freedoms import problems
    bad = problems(doc)
    if bad:
        raise ValueError(f"{path}: freedoms: " + "; ".join(bad))
    from .quantities import QUANTITIES
    unknown = [c["id"] for c in doc["claims"] if c["quantity"]["name"] not in QUANTITIES]
    if unknown:
        raise ValueError(f"{path}: claims with an unknown quantity: {unknown}")
    return doc
