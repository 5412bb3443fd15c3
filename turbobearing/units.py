"""Edge units: model files and the command line use these; everything inside is SI.

Multiply an edge value by the constant to get SI; divide an SI value by it to get the edge unit.
"""

import math

MM = 1e-3  # mm -> m
UM = 1e-6  # µm -> m
GPA = 1e9  # GPa -> Pa
MPA = 1e6  # MPa -> Pa
MPAS = 1e-3  # mPa·s -> Pa·s (dynamic viscosity)
G_MM = 1e-6  # g·mm -> kg·m (static unbalance)
G_MM2 = 1e-9  # g·mm² -> kg·m² (couple unbalance)
RPM = 2.0 * math.pi / 60.0  # rpm -> rad/s
DEG = math.pi / 180.0  # degree -> rad
ZERO_CELSIUS = 273.15  # °C offset to K


def celsius_to_kelvin(t_c):
    return t_c + ZERO_CELSIUS


def kelvin_to_celsius(t_k):
    return t_k - ZERO_CELSIUS
