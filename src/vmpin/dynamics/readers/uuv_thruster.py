"""Thruster format ``uuv_simulator``: the thruster plugin (``libuuv_thruster_ros_plugin.so``).

What the block holds (uuv_simulator's ``ThrusterPlugin.cc``): ``<linkName>`` (the thruster
link, on which the force acts), ``<jointName>`` (optional: the propeller joint, spun for the
visualization only), ``<thrusterID>``, ``<gain>``, ``<clampMin>``/``<clampMax>`` (the input
command's clamp), ``<thrust_efficiency>``, ``<propeller_efficiency>``, ``<dynamics>`` (the
propeller's response, e.g. ``FirstOrder`` with ``timeConstant``) and ``<conversion>`` (rotor
speed to thrust: ``Basic`` with ``rotorConstant``, ``thrust = c w |w|``; ``LinearInterp`` with
``inputValues``/``outputValues``). The plugin applies ``(thrust, 0, 0)`` in the thruster link's
frame (``AddRelativeForce``): the thrust acts along the thruster link's x axis.

Limits: ``<thrustMin>``/``<thrustMax>`` where the block gives them; else the steady-state thrust
of the clamped command, ``e_t * convert(e_p * gain * clamp)``, for the Basic and LinearInterp
conversions; else unbounded.
"""

from __future__ import annotations

import xml.etree.ElementTree as ET

import numpy as np

from ...errors import InvalidModel
from ..thrusters import ThrusterSpec
from .registry import ThrusterFormat
from .xml_values import number, numbers


def is_uuv_thruster(plugin: ET.Element) -> bool:
    text = (plugin.get("filename") or "").lower()
    return "uuv" in text and "thruster" in text


def read(plugin: ET.Element, where: str) -> ThrusterSpec:
    link = (plugin.findtext("linkName") or "").strip()
    if not link:
        raise InvalidModel("the uuv_simulator thruster plugin has no <linkName>", file=where, element="<linkName>")
    joint = (plugin.findtext("jointName") or "").strip() or None
    ident = (plugin.findtext("thrusterID") or "").strip()
    name = plugin.get("name") or f"thruster_{ident or link}"
    params = {tag: number(plugin, tag, where, default) for tag, default in
              (("gain", 1.0), ("thrust_efficiency", 1.0), ("propeller_efficiency", 1.0))}
    conversion = plugin.find("conversion")
    kind = (conversion.findtext("type") or "").strip() if conversion is not None else ""
    params["conversion"] = kind
    convert = None
    if kind == "Basic":
        c = number(conversion, "rotorConstant", where, float("nan"))
        params["rotorConstant"] = c
        convert = lambda w: c * w * abs(w)                                 # noqa: E731
    elif kind == "LinearInterp":
        xs, ys = numbers(conversion.find("inputValues"), where), numbers(conversion.find("outputValues"), where)
        params["inputValues"], params["outputValues"] = xs.tolist(), ys.tolist()
        convert = lambda w: float(np.interp(w, xs, ys))                     # noqa: E731
    lo, hi = -np.inf, np.inf
    if plugin.find("thrustMin") is not None or plugin.find("thrustMax") is not None:
        lo, hi = number(plugin, "thrustMin", where, -np.inf), number(plugin, "thrustMax", where, np.inf)
    elif convert is not None and plugin.find("clampMin") is not None and plugin.find("clampMax") is not None:
        scale = params["propeller_efficiency"] * params["gain"]
        ends = [params["thrust_efficiency"] * convert(scale * number(plugin, tag, where, 0.0))
                for tag in ("clampMin", "clampMax")]
        lo, hi = min(ends), max(ends)
    return ThrusterSpec(name, link=link, joint=joint, along="link x", thrust_min=lo, thrust_max=hi,
                        parameters=params, source=f"{where}: uuv_simulator thruster plugin '{name}'")


THRUSTER_FORMAT = ThrusterFormat("uuv_simulator", is_uuv_thruster, read)
