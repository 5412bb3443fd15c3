"""Squeeze film damper: a non-rotating journal film, its short-damper closed forms and its forces.

The damper of a ball-bearing cartridge is an ordinary film of ``turbobearing.film`` whose members do not
spin (w_in = w_out = 0): the cartridge (inner member) squeezes the oil against the housing. Any film
model serves (``short``: Ocvirk with the π-film or, ``cavitation = "none"``, the full 2π film;
``database``; ``reynolds``: finite differences with grooves and cavitation).

Short-damper closed forms (Vance, *Rotordynamics of Turbomachinery*, § 6; San Andrés' SFD notes) for a
centred circular orbit of radius e = ε c at whirl speed ω, force on the journal in the rotating radial
(along e) and tangential (along the whirl) directions, with F0 = μ R L³ ω / c²:

    π film:  F_r = −F0 · 2 ε² / (1 − ε²)²,   F_t = −F0 · π ε / (2 (1 − ε²)^1.5)
    2π film: F_r = 0,                        F_t = −F0 · π ε / (1 − ε²)^1.5

so the small-orbit damping is C = π μ R L³ / (2 c³) (π film) or twice that (2π film).
"""

from __future__ import annotations

import math

import numpy as np

from turbobearing.errors import ParameterError, check_range
from turbobearing.film import outputs as fo

FILMS = ("pi", "2pi")


def _check(radius, length, clearance, viscosity, eps, film):
    check_range("radius", radius, 0.0, lo_inclusive=False, unit=" m")
    check_range("length", length, 0.0, lo_inclusive=False, unit=" m")
    check_range("clearance", clearance, 0.0, lo_inclusive=False, unit=" m")
    check_range("viscosity", viscosity, 0.0, lo_inclusive=False, unit=" Pa s")
    check_range("eps", eps, 0.0, 1.0, hi_inclusive=False)
    if film not in FILMS:
        raise ParameterError(f"film = {film!r} is not one of {', '.join(FILMS)}")


def short_sfd_forces(radius, length, clearance, viscosity, eps, whirl_rad_s, film="pi") -> tuple[float, float]:
    """(radial, tangential) force (N) of the short damper on a centred circular orbit (closed form)."""
    _check(radius, length, clearance, viscosity, eps, film)
    w = check_range("whirl_rad_s", whirl_rad_s, unit=" rad/s")
    f0 = viscosity * radius * length**3 * w / clearance**2
    q = 1.0 - eps * eps
    if film == "pi":
        return -f0 * 2.0 * eps * eps / (q * q), -f0 * math.pi * eps / (2.0 * q**1.5)
    return 0.0, -f0 * math.pi * eps / q**1.5


def short_sfd_damping(radius, length, clearance, viscosity, film="pi") -> float:
    """Small-orbit direct damping (N s/m) of the short damper: π μ R L³ / (2 c³), doubled for the 2π film."""
    _check(radius, length, clearance, viscosity, 0.0, film)
    c = math.pi * viscosity * radius * length**3 / (2.0 * clearance**3)
    return c if film == "pi" else 2.0 * c


def circular_orbit_forces(radius, length, clearance, viscosity, eps, whirl_rad_s, film="pi", model="short",
                          grid=(121, 21)) -> tuple[float, float]:
    """(radial, tangential) force (N) on a damper journal whirling on a centred circular orbit of radius
    ε c at ``whirl_rad_s``, from the film kernel a cartridge uses: ``model`` "short" (π film, or the full
    2π film) or "reynolds" (finite-difference Reynolds on ``grid``, Reynolds cavitation: π film only).
    Radial is along the eccentricity, tangential along the whirl; the journal is at (ε c, 0) moving +y.
    """
    _check(radius, length, clearance, viscosity, eps, film)
    w = check_range("whirl_rad_s", whirl_rad_s, unit=" rad/s")
    if model == "short":
        from turbobearing.film.short import pack_short, short_film

        kernel, prm, ws = short_film, pack_short(full_film=film == "2pi"), np.zeros(0)
    elif model == "reynolds":
        if film != "pi":
            raise ParameterError("the Reynolds film holds p >= p_cav (π film); the 2π film needs model = 'short'")
        from turbobearing.film import geometry as fg
        from turbobearing.film.direct_flat import pack_reynolds_flat, reynolds_film_flat

        geo = fg.FilmGeometry(D=2.0 * radius, L=length, c=clearance)
        prm, ws = pack_reynolds_flat(geo, fg.Grid(*grid), cavitation="reynolds", tol=1e-10)
        kernel = reynolds_film_flat
    else:
        raise ParameterError(f"model = {model!r} is not one of short, reynolds")
    out = np.zeros(fo.N_OUT)
    e = eps * clearance
    kernel(e, 0.0, 0.0, e * w, 0.0, 0.0, 2.0 * radius, length, clearance, viscosity, 0.0, prm, ws, out)
    return float(out[fo.FX]), float(out[fo.FY])
