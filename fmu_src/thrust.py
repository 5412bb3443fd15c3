"""FMU of the fixed-geometry hydrodynamic thrust bearing (``[[axial_bearing]] kind = "thrust"``)."""

from turbobearing.cosim.bearing import ThrustComponent

from .bearing import TbBearingSlave


class ThrustBearing(TbBearingSlave):
    description = ("turbobearing fixed-geometry thrust bearing (tapered-land sector pads on both faces of a collar): "
                   "collar axial position and velocity and shaft speed in; axial force, friction torque, power loss, "
                   "oil flow, per-face film thickness, pressure, temperature and contact out; the face temperatures "
                   "integrated inside")
    component_class = ThrustComponent
