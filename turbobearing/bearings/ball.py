"""Public face of the angular-contact ball bearing: the contact laws and the bearing model.

The laws live in ``ball_contact`` (Hertz, Hamrock–Dowson EHL film, EHL stiffness and damping, flash
temperature), the squeeze film damper in ``sfd``, the bearing kernel and its ``Bearing`` in ``ball_sfd``;
this module gathers what scripts and checks call.
"""

from turbobearing.bearings.ball_contact import (  # noqa: F401
    EHLFilm,
    HertzContact,
    ehl_film_thickness,
    hertz_point_contact,
)
