"""Thruster format ``gz-sim``: the Thruster system (``gz-sim-thruster-system``).

What the block holds (gz-sim ``src/systems/thruster/``): ``<joint_name>`` (the propeller
joint: the thrust acts along its axis, at its origin, on its child link), ``<thrust_coefficient>``
``C_t``, ``<fluid_density>`` ``rho``, ``<propeller_diameter>`` ``D`` (``thrust = C_t rho D^4 w |w|``
for a rotor speed command), ``<max_thrust_cmd>``/``<min_thrust_cmd>`` (the command's limits,
default 1000 and -1000), ``<use_angvel_cmd>`` (or the older ``<velocity_control>``: the command
is the propeller's speed, not the thrust). The limits here are thrusts (N): the command limits,
through ``C_t rho D^4 w |w|`` when the command is a speed.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

from ...errors import InvalidModel
from ..thrusters import ThrusterSpec
from .registry import ThrusterFormat
from .xml_values import flag, number


def is_gz_thruster(plugin: ET.Element) -> bool:
    text = f"{plugin.get('filename', '')} {plugin.get('name', '')}".lower()
    return "thruster" in text and ("gz" in text or "ignition" in text) and "uuv" not in text


def read(plugin: ET.Element, where: str) -> ThrusterSpec:
    joint = (plugin.findtext("joint_name") or "").strip()
    if not joint:
        raise InvalidModel("the gz-sim Thruster plugin has no <joint_name>", file=where, element="<joint_name>")
    params = {"thrust_coefficient": number(plugin, "thrust_coefficient", where, 1.0),
              "fluid_density": number(plugin, "fluid_density", where, 1000.0),
              "propeller_diameter": number(plugin, "propeller_diameter", where, 0.02)}
    speed_command = any(plugin.find(tag) is not None and flag(plugin, tag, where)
                        for tag in ("use_angvel_cmd", "velocity_control"))
    params["speed_command"] = speed_command
    lo, hi = number(plugin, "min_thrust_cmd", where, -1000.0), number(plugin, "max_thrust_cmd", where, 1000.0)
    if speed_command:
        k = params["thrust_coefficient"] * params["fluid_density"] * params["propeller_diameter"] ** 4
        lo, hi = sorted((k * lo * abs(lo), k * hi * abs(hi)))
    return ThrusterSpec(joint, joint=joint, along="joint axis", thrust_min=lo, thrust_max=hi, parameters=params,
                        source=f"{where}: gz-sim Thruster on joint '{joint}'")


THRUSTER_FORMAT = ThrusterFormat("gz-sim", is_gz_thruster, read)
