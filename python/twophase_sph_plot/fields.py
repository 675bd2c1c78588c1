"""Names, symbols and units of the fields the library writes (io/simulation_io.hpp)."""

FIELD_LABELS = {
    "sediment_fraction": (r"sediment fraction $\alpha_s$", "-"),
    "pressure": (r"pressure $p$", "Pa"),
    "water_partial_density": (r"water partial density $\alpha_f\rho_f$", r"kg/m$^3$"),
    "water_density": (r"water density $\rho_f$", r"kg/m$^3$"),
    "density": (r"density $\rho$", r"kg/m$^3$"),
    "sediment_pressure": (r"sediment pressure $p_s$", "Pa"),
    "velocity": (r"water speed $|\mathbf{u}_f|$", "m/s"),
    "sediment_velocity": (r"sediment speed $|\mathbf{u}_s|$", "m/s"),
    "kind": ("particle kind", "-"),
    "id": ("particle id", "-"),
}


def field_label(name):
    """The axis/colour-bar label of a field, with its unit: 'pressure $p$ (Pa)'."""
    text, unit = FIELD_LABELS.get(name, (name.replace("_", " "), ""))
    return f"{text} ({unit})" if unit and unit != "-" else text
