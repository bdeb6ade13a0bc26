"""The names docs/data-format.md gives the elements of a run file (section 1), and the contact
partner kinds, read from the file's `/contacts@partner_kinds`, never as bare integers."""
from .errors import ContractError

DISKS = "particles/disks"
POSITION, VELOCITY, ANGULAR_VELOCITY = "position", "velocity", "angular_velocity"
TIME_SERIES = (POSITION, VELOCITY, ANGULAR_VELOCITY)        # each /step, /time, /value
RADIUS, SPECIES, MASS = "radius", "species", "mass"         # time-independent elements
OBSERVABLES = "observables"
CONTACTS = "contacts"
CONTACT_FIELDS = ("step", "time", "offset", "i", "partner_kind", "j", "normal", "fn", "ft")
WALLS = ("inner", "outer")
SCENE_POSITIONS = ("initial_position", "compressed_position")
PHASES = "scene/phases"                 # the scene's phases: attr PHASE_NAMES, a group per phase
PHASE_NAMES = "names"                   # attribute of PHASES: the phase names, in time order
PHASE_START, PHASE_END = "start", "end"  # attributes of PHASES/<name> (s, simulated time; attr unit)
PHASE_MEASURED = "measured"             # attribute of PHASES: the phase the analysis measures times from
SHEAR = "shear"                         # the measured phase of the scenes that shear, and of files without PHASE_MEASURED
# Files whose PHASES holds attributes only (no PHASE_NAMES): the start of shear is this one.
ATTR_ONLY_SHEAR_START = "relaxation_end"
PARAMETERS = "parameters"               # attrs: config (resolved, JSON), derived (JSON)

# docs/data-format.md section 1: /contacts@partner_kinds, index = the int8 value of partner_kind.
PARTNER_KINDS = ("disk", "inner_wall", "outer_wall", "inner_bump", "outer_bump")
PARTNER_KINDS_ATTR = "partner_kinds"


def partner_kinds(names, where="file"):
    """The contract's names for the stored /contacts@partner_kinds (index = int8 value)."""
    out = []
    for raw in names:
        name = raw.decode() if isinstance(raw, bytes) else str(raw)
        if name not in PARTNER_KINDS:
            raise ContractError(f"{where}: /contacts@{PARTNER_KINDS_ATTR} holds {name!r}, "
                                f"not one of {list(PARTNER_KINDS)}")
        out.append(name)
    if len(set(out)) != len(out):
        raise ContractError(f"{where}: /contacts@{PARTNER_KINDS_ATTR} repeats a name: {out}")
    return tuple(out)
