"""Haff's law for a freely cooling granular gas of one disk size (the kernel's cooling scene):
T(t) = T0 / (1 + t / tau)^2, T the mean kinetic energy per disk, with the two-dimensional Enskog
rate 1/tau = (1 - e^2) sigma n chi sqrt(pi T0 / m) / 2 (sigma the diameter, n the number density,
chi the pair correlation at contact). It follows from the mean energy a collision loses,
(1 - e^2) T, and the collision rate per disk, 2 sigma n chi sqrt(pi T / m)."""
import numpy as np

KINETIC = "kinetic_energy_translational"


def chi_henderson(phi):
    """Henderson's contact value of the pair correlation of hard disks at area fraction phi."""
    return (1 - 7 * phi / 16) / (1 - phi) ** 2


def tau(e, sigma, density, t0, mass):
    """Haff's time (s) for restitution e, diameter sigma (m), number density (m-2), T0 (J), mass (kg)."""
    phi = density * np.pi * sigma ** 2 / 4
    return 2 / ((1 - e ** 2) * sigma * density * chi_henderson(phi) * np.sqrt(np.pi * t0 / mass))


def law(t, tau_):
    """T(t) / T0."""
    return 1 / (1 + np.asarray(t, float) / tau_) ** 2


def fitted_tau(t, ratio):
    """tau of the least-squares line 1/sqrt(T/T0) - 1 = t / tau through the origin."""
    t, y = np.asarray(t, float), 1 / np.sqrt(np.asarray(ratio, float)) - 1
    slope = float(np.dot(t, y) / np.dot(t, t))
    return 1 / slope


def gas_of(run):
    """What Haff's formula needs from a cooling run (contract.Run): disks, diameter, number density,
    mass, the disk-disk restitution the kernel integrates (the derived pair's e_n_exact) and the
    kinetic energy per disk against time. Refuses a gas of more than one size."""
    sizes = np.unique(np.asarray(run.radius))
    if sizes.size != 1:
        raise ValueError(f"{run.path}: Haff's formula is for one disk size, the gas has {sizes.size}")
    species = run.config["species"][int(np.asarray(run.species)[0])]["name"]
    pair = run.derived["pairs"][f"{species}-{species}"]
    r_in, r_out = float(run.walls["inner"]["radius"]), float(run.walls["outer"]["radius"])
    n = int(run.radius.size)
    t, energy, _ = run.observables[KINETIC]
    return {"disks": n, "sigma": 2 * float(sizes[0]), "density": n / (np.pi * (r_out ** 2 - r_in ** 2)),
            "mass": 2 * float(pair["m_eff"]), "e": float(pair["e_n_exact"]),
            "time": np.asarray(t, float), "temperature": np.asarray(energy, float) / n}
