"""FMU of the whole rotor-bearing system of the model file (housings in, motion and housing forces out)."""

from turbobearing.cosim.turbocharger import TurbochargerComponent

from ._base import TbSlave


class TurbochargerSystem(TbSlave):
    description = ("turbobearing turbocharger: the monolithic rotor-bearing model (Craig-Bampton rotor, every "
                   "bearing with its internal states) as one block; bearing housing kinematics in; shaft speed, "
                   "output-point and journal motion, forces on the housings and all bearing diagnostics out")

    def make_component(self, model_source):
        return TurbochargerComponent(model_source)
