"""Importing this puts the repository root on sys.path, so scripts can import shearcell_analysis.

Snakemake runs a copy of each script from .snakemake/scripts/ but keeps the script's own
directory on sys.path, so this module's real location is the anchor.
"""
import sys
from pathlib import Path

ROOT = Path(__file__).resolve().parent.parent.parent
if str(ROOT) not in sys.path:
    sys.path.insert(0, str(ROOT))
