"""FMU of the angular-contact ball bearing with squeeze film damper (kind = "ball_sfd")."""

from turbobearing.cosim.bearing import BallSFDComponent

from .bearing import TbBearingSlave


class BallBearingSFD(TbBearingSlave):
    description = ("turbobearing angular-contact ball bearing in a squeeze-film-damped cartridge: journal and housing "
                   "kinematics in; forces, friction torques, linearised stiffness/damping, per-race Hertz pressure, "
                   "EHL films, slide-to-roll ratios, flash temperatures and damper diagnostics out; cartridge motion, "
                   "cage angle and the axial share integrated inside")
    component_class = BallSFDComponent
