"""Numbers as the report prints them."""
import math


def num(v) -> str:
    if v is None:
        return "—"
    v = float(v)
    if not math.isfinite(v):
        return str(v)
    if v == 0:
        return "0"
    if 1e-3 <= abs(v) < 1e4:
        return f"{v:.4g}"
    return f"{v:.3e}"


def pm(v, e) -> str:
    if e is None or not e or not math.isfinite(float(e)):
        return num(v)
    return f"{num(v)} ± {num(e)}"
