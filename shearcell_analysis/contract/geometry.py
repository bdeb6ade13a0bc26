"""The geometry of a run: the lengths and speeds the normalisation uses (docs/data-format.md
section 2)."""
from dataclasses import dataclass

from .errors import ContractError


@dataclass(frozen=True)
class Geometry:
    d_small: float      # diameter of species 0 (m)
    r_in: float         # inner ring radius (m)
    r_out: float        # outer ring radius, final (m)
    omega_in: float     # s-1, counter-clockwise positive
    omega_out: float

    @classmethod
    def from_config(cls, config, where="config"):
        """From a resolved kernel config (/parameters@config, or a NetCDF file's `config`)."""
        try:
            walls = config["walls"]
            return cls(float(config["species"][0]["diameter"]), float(walls["inner"]["radius"]),
                       float(walls["outer"]["radius"]), float(walls["inner"].get("omega", 0.0)),
                       float(walls["outer"].get("omega", 0.0)))
        except (KeyError, IndexError, TypeError) as e:
            raise ContractError(f"{where}: the resolved config lacks a geometry key: {e}") from None

    @classmethod
    def from_run(cls, run):
        """The rings as the run file's /walls state them (final radii); d_small from the config."""
        species = run.config.get("species")
        d = float(species[0]["diameter"]) if species else float(2 * run.radius[run.species == 0][0])
        w = run.walls
        return cls(d, float(w["inner"]["radius"]), float(w["outer"]["radius"]),
                   float(w["inner"]["omega"]), float(w["outer"]["omega"]))

    @property
    def drive(self):
        """(ring name, signed wall speed omega R) of the ring that drives the shear: the inner
        one unless it stands still (docs/data-format.md section 2)."""
        if self.omega_in != 0.0:
            return "inner", self.omega_in * self.r_in
        return "outer", self.omega_out * self.r_out

    @property
    def gap(self):
        """Width of the gap in d_small."""
        return (self.r_out - self.r_in) / self.d_small

    def as_dict(self):
        return {"d_small": self.d_small, "r_in": self.r_in, "r_out": self.r_out,
                "omega_in": self.omega_in, "omega_out": self.omega_out}
